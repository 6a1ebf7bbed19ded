#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QJsonObject>
#include <QStringList>
#include <cstdio>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/IcpAblation.h"
#include "core/RegistrationBench.h"
#include "headset/common/AtomicFile.h"

namespace plumb::cli {
namespace {

QCommandLineOption valueOption(const char* name, const char* help, const QString& fallback) {
  return QCommandLineOption(QString::fromLatin1(name), QString::fromLatin1(help),
                            QStringLiteral("VALUE"), fallback);
}

void printTable(const std::vector<MethodSummary>& methods, const QJsonObject& all) {
  std::printf("%-14s %7s %9s %10s %10s %10s %10s %9s %9s %8s %9s\n", "method", "trials", "success",
              "false-conf", "med t cm", "p95 t cm", "med r deg", "med ms", "p95 ms", "RSS MB",
              "ms ratio");
  // Ratios are to the first method: Plumb (or the ablation standing in for it).
  const double plumbMs = all.value(QString::fromStdString(methods.front().name))
                             .toObject()
                             .value(QStringLiteral("median_ms"))
                             .toDouble();
  for (const MethodSummary& m : methods) {
    const QJsonObject s = all.value(QString::fromStdString(m.name)).toObject();
    const auto v = [&](const char* key) { return s.value(QLatin1String(key)).toDouble(); };
    std::printf("%-14s %7.0f %8.1f%% %9.1f%% %10.2f %10.2f %10.3f %9.0f %9.0f %8.0f %8.1fx\n",
                m.name.c_str(), v("trials"), 100 * v("success_rate"),
                100 * v("false_confident_rate"), 100 * v("median_t_err_m"), 100 * v("p95_t_err_m"),
                v("median_r_err_deg"), v("median_ms"), v("p95_ms"), v("peak_rss_mb"),
                plumbMs > 0 ? v("median_ms") / plumbMs : 0.0);
  }
  const QJsonObject stages = all.value(QString::fromStdString(methods.front().name))
                                 .toObject()
                                 .value(QStringLiteral("median_stage_ms"))
                                 .toObject();
  if (!stages.isEmpty()) {
    std::printf("%s median ms per stage:", methods.front().name.c_str());
    for (auto it = stages.begin(); it != stages.end(); ++it)
      std::printf(" %s %.0f", it.key().toUtf8().constData(), it.value().toDouble());
    std::printf("\n");
  }
}

}  // namespace

int benchCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("what"), QStringLiteral("registration"));
  const RegistrationOptions defaults;
  const QCommandLineOption pack = valueOption("pack", "Pack of the site.", {});
  const QCommandLineOption model =
      valueOption("model", "Model the pack was made from (the simulated as-built).", {});
  const QCommandLineOption trials = valueOption("trials", "Number of random trials.", "20");
  const QCommandLineOption seed = valueOption("seed", "Seed of the trials.", "1");
  const QCommandLineOption coarse =
      valueOption("coarse-iterations", "RANSAC iterations per workspace, coarse stage.",
                  QString::number(defaults.coarseIterations));
  const QCommandLineOption fine =
      valueOption("fine-iterations", "RANSAC iterations per candidate, precision stage.",
                  QString::number(defaults.fineIterations));
  const QCommandLineOption candidates =
      valueOption("candidates", "Workspaces passed to the precision stage.",
                  QString::number(defaults.fineCandidates));
  const QCommandLineOption epsilon =
      valueOption("feature-epsilon", "Approximate feature search tolerance (0: exact).",
                  QString::number(double(defaults.featureSearchEpsilon)));
  const QCommandLineOption peers = valueOption(
      "peers", "Peers run on the same inputs: open3d (RANSAC + ICP), fgr, pcl (comma-separated).",
      {});
  const QCommandLineOption peerTrials =
      valueOption("peer-trials", "Trials also given to the peers.", "3");
  const QCommandLineOption memoryTrials = valueOption(
      "memory-trials", "Trials also registered by 'plumb register' to measure its memory.", "3");
  const QCommandLineOption work = valueOption("work", "Folder for the peers' inputs.",
                                              QDir::temp().filePath(QStringLiteral("plumb-bench")));
  const QCommandLineOption coarseLevel(
      QStringLiteral("coarse-level-features"),
      QStringLiteral("Coarse stage on the coarse level's own descriptors (the reference method)."));
  const QCommandLineOption noEdges(
      QStringLiteral("no-edge-aware"),
      QStringLiteral("Correspondences from every point (regular decimation only)."));
  const QCommandLineOption noCoarse(
      QStringLiteral("no-coarse-stage"),
      QStringLiteral("Single-pass RANSAC: the precision stage on every workspace."));
  const QCommandLineOption wholeBuilding(
      QStringLiteral("whole-building"),
      QStringLiteral(
          "Instead of Plumb's stages: one RANSAC over the whole building as one cloud."));
  const QCommandLineOption csv = valueOption(
      "csv", "Also write the summary to FILE and every trial to FILE with .trials.csv.", {});
  const QCommandLineOption icpAblation(
      QStringLiteral("icp-ablation"),
      QStringLiteral("Instead: ICP radius schedules from low, medium and high initial errors."));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  parser.addOptions({pack,          model,      trials,      seed,    coarse,
                     fine,          candidates, epsilon,     peers,   peerTrials,
                     memoryTrials,  work,       coarseLevel, noEdges, noCoarse,
                     wholeBuilding, csv,        icpAblation, json,    quiet});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Benchmark registration on simulated sweeps."), exitCode))
    return exitCode;
  return runGuarded([&] {
    if (parser.positionalArguments() != QStringList{QStringLiteral("registration")} ||
        !parser.isSet(pack) || !parser.isSet(model))
      throw Error(ErrorCode::InvalidArgument, {},
                  "usage: plumb bench registration --pack PACK --model MODEL --trials N");
    if (parser.isSet(icpAblation)) {
      IcpAblationRequest ablation;
      ablation.packPath = parser.value(pack);
      ablation.modelPath = parser.value(model);
      ablation.trials = int(numberOption(parser, QStringLiteral("trials")));
      ablation.seed = std::uint64_t(numberOption(parser, QStringLiteral("seed")));
      const QJsonObject table = runIcpAblation(ablation, consoleProgress(parser.isSet(quiet)));
      if (parser.isSet(json)) {
        printJson(QJsonObject{{"ablations", QJsonObject{{"icp", table}}}});
        return kExitOk;
      }
      std::printf("%-7s %-12s %10s %10s %10s %10s\n", "start", "schedule", "med t cm", "med r deg",
                  "RMSE cm", "converged");
      for (const char* start : {"low", "medium", "high"}) {
        for (const char* schedule : {"multi-scale", "coarse", "medium", "fine"}) {
          const QJsonObject c = table.value(QLatin1String(start))
                                    .toObject()
                                    .value(QLatin1String(schedule))
                                    .toObject();
          std::printf("%-7s %-12s %10.2f %10.3f %10.2f %9.0f%%\n", start, schedule,
                      100 * c.value(QStringLiteral("median_t_err_m")).toDouble(),
                      c.value(QStringLiteral("median_r_err_deg")).toDouble(),
                      100 * c.value(QStringLiteral("median_rmse_m")).toDouble(),
                      100 * c.value(QStringLiteral("converged_rate")).toDouble());
        }
      }
      return kExitOk;
    }
    RegistrationBenchRequest request;
    request.packPath = parser.value(pack);
    request.modelPath = parser.value(model);
    request.trials = int(numberOption(parser, QStringLiteral("trials")));
    request.seed = std::uint64_t(numberOption(parser, QStringLiteral("seed")));
    request.options.coarseIterations =
        int(numberOption(parser, QStringLiteral("coarse-iterations")));
    request.options.fineIterations = int(numberOption(parser, QStringLiteral("fine-iterations")));
    request.options.fineCandidates = int(numberOption(parser, QStringLiteral("candidates")));
    request.options.featureSearchEpsilon =
        float(numberOption(parser, QStringLiteral("feature-epsilon")));
    request.options.coarseFromFineFeatures = !parser.isSet(coarseLevel);
    request.options.edgeAware = !parser.isSet(noEdges);
    request.options.coarseStage = !parser.isSet(noCoarse);
    request.wholeBuilding = parser.isSet(wholeBuilding);
    for (const QString& p : parser.value(peers).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      if (p != QLatin1String("open3d") && p != QLatin1String("fgr") && p != QLatin1String("pcl"))
        throw Error(ErrorCode::InvalidArgument, {}, "--peers takes open3d, fgr and pcl");
      request.peers.append(p);
    }
    request.peerTrials = int(numberOption(parser, QStringLiteral("peer-trials")));
    request.workFolder = parser.value(work);
    request.memoryTrials = int(numberOption(parser, QStringLiteral("memory-trials")));
    request.plumbExecutable = QCoreApplication::applicationFilePath();
    request.peerScript = QStringLiteral(PLUMB_PEER_SCRIPT);
    request.pclPeer = QStringLiteral(PLUMB_PCL_PEER);
    const std::vector<MethodSummary> methods =
        runRegistrationTrials(request, consoleProgress(parser.isSet(quiet)));
    QJsonObject all;
    for (const MethodSummary& m : methods) all.insert(QString::fromStdString(m.name), m.json());
    if (parser.isSet(csv)) {
      const std::string path = parser.value(csv).toStdString();
      writeFileAtomically(path, summaryCsv(methods));
      writeFileAtomically(path + ".trials.csv", trialsCsv(methods));
    }
    if (parser.isSet(json))
      printJson(QJsonObject{{"methods", all}});
    else
      printTable(methods, all);
    return kExitOk;
  });
}

}  // namespace plumb::cli
