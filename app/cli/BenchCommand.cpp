#include <QCoreApplication>
#include <QDir>
#include <QJsonObject>
#include <cstdio>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/IcpAblation.h"
#include "core/RegistrationBench.h"
#include "headset/common/AtomicFile.h"

namespace plumb::cli {
namespace {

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
  const QJsonObject first = all.value(QString::fromStdString(methods.front().name)).toObject();
  const double twins = first.value(QStringLiteral("twin_trials")).toDouble();
  std::printf(
      "%s: %.0f trials in rooms with a twin, %.1f%% of them ambiguous with the right pose "
      "named or right; %.1f%% success on the others\n",
      methods.front().name.c_str(), twins,
      100 * first.value(QStringLiteral("twin_ambiguous_or_right_rate")).toDouble(),
      100 * first.value(QStringLiteral("non_twin_success_rate")).toDouble());
  const QJsonObject stages = first.value(QStringLiteral("median_stage_ms")).toObject();
  if (!stages.isEmpty()) {
    std::printf("%s median ms per stage:", methods.front().name.c_str());
    for (auto it = stages.begin(); it != stages.end(); ++it)
      std::printf(" %s %.0f", it.key().toUtf8().constData(), it.value().toDouble());
    std::printf("\n");
  }
  const QJsonObject perOperation = first.value(QStringLiteral("stage_ns_per_operation")).toObject();
  if (!perOperation.isEmpty()) {
    std::printf("%s median ns per operation (fused pixel, described point, query, hypothesis):",
                methods.front().name.c_str());
    for (auto it = perOperation.begin(); it != perOperation.end(); ++it)
      std::printf(" %s %.0f", it.key().toUtf8().constData(), it.value().toDouble());
    std::printf("\n");
  }
}

void printIcpTable(const QJsonObject& table) {
  std::printf("%-7s %-12s %10s %10s %10s %10s\n", "start", "schedule", "med t cm", "med r deg",
              "RMSE cm", "converged");
  for (const char* start : {"low", "medium", "high"}) {
    for (const char* schedule : {"multi-scale", "coarse", "medium", "fine"}) {
      const QJsonObject c =
          table.value(QLatin1String(start)).toObject().value(QLatin1String(schedule)).toObject();
      std::printf("%-7s %-12s %10.2f %10.3f %10.2f %9.0f%%\n", start, schedule,
                  100 * c.value(QStringLiteral("median_t_err_m")).toDouble(),
                  c.value(QStringLiteral("median_r_err_deg")).toDouble(),
                  100 * c.value(QStringLiteral("median_rmse_m")).toDouble(),
                  100 * c.value(QStringLiteral("converged_rate")).toDouble());
    }
  }
}

// What the benchmark and the ICP ablation both take: the site and the trials.
template <typename Request>
Request trialsRequest(const Arguments& args) {
  Request request;
  request.packPath = args.text("pack");
  request.modelPath = args.text("model");
  request.trials = args.integer("trials");
  request.seed = args.count("seed");
  return request;
}

int runIcpAblationCommand(const Arguments& args) {
  const auto ablation = trialsRequest<IcpAblationRequest>(args);
  const QJsonObject table = runIcpAblation(ablation, consoleProgress(args.isSet("quiet")));
  return printOutcome(args, QJsonObject{{"ablations", QJsonObject{{"icp", table}}}},
                      [&] { printIcpTable(table); });
}

QStringList peers(const Arguments& args) {
  QStringList names = args.text("peers").split(QLatin1Char(','), Qt::SkipEmptyParts);
  for (const QString& p : names)
    if (p != QLatin1String("open3d") && p != QLatin1String("fgr") && p != QLatin1String("pcl"))
      throw UsageError("--peers takes open3d, fgr and pcl, not '" + p.toStdString() + "'");
  return names;
}

/// --capture: one kind, or "mixed" (sweep, partial and roam in turn).
std::vector<CaptureKind> captures(const Arguments& args) {
  const std::string name = args.text("capture").toStdString();
  if (name == "mixed") return {CaptureKind::Sweep, CaptureKind::Partial, CaptureKind::Roam};
  return {captureKindFromName(name).value_or(CaptureKind::Standard)};
}

RegistrationBenchRequest benchRequest(const Arguments& args) {
  auto request = trialsRequest<RegistrationBenchRequest>(args);
  request.captures = captures(args);
  request.asBuilt = args.text("as-built") == QLatin1String("mixed");
  readRansacOptions(args, request.options);
  request.options.featureSearchEpsilon = float(args.number("feature-epsilon"));
  request.options.coarseFromFineFeatures = !args.isSet("coarse-level-features");
  request.options.edgeAware = !args.isSet("no-edge-aware");
  request.options.coarseStage = !args.isSet("no-coarse-stage");
  request.wholeBuilding = args.isSet("whole-building");
  request.expectedPoseTrials = args.isSet("expected-pose-trials");
  request.meshCaptures = args.isSet("mesh-captures");
  request.expectedPose.radiusM = float(args.number("expected-radius"));
  request.expectedPose.headingDeg = float(args.number("expected-heading"));
  request.peers = peers(args);
  request.peerTrials = args.integer("peer-trials");
  request.workFolder = args.text("work");
  request.memoryTrials = args.integer("memory-trials");
  request.plumbExecutable = QCoreApplication::applicationFilePath();
  request.peerScript = QStringLiteral(PLUMB_PEER_SCRIPT);
  request.pclPeer = QStringLiteral(PLUMB_PCL_PEER);
  return request;
}

int runBenchCommand(const Arguments& args) {
  if (args.isSet("icp-ablation")) return runIcpAblationCommand(args);
  const RegistrationBenchRequest request = benchRequest(args);
  const std::vector<MethodSummary> methods =
      runRegistrationTrials(request, consoleProgress(args.isSet("quiet")));
  QJsonObject all;
  for (const MethodSummary& m : methods) all.insert(QString::fromStdString(m.name), m.json());
  if (args.isSet("csv")) {
    const std::string path = args.text("csv").toStdString();
    writeFileAtomically(path, summaryCsv(methods));
    writeFileAtomically(path + ".trials.csv", trialsCsv(methods));
  }
  return printOutcome(args, QJsonObject{{"methods", all}}, [&] { printTable(methods, all); });
}

}  // namespace

Command benchRegistrationCommand() {
  const RegistrationOptions defaults;
  CommandSpec spec{
      "bench registration",
      "Benchmark registration on simulated sweeps: success, errors and times.",
      {},
      std::vector<OptionSpec>{packOption(),
                              modelOption("Model the pack was made from (the simulated as-built)."),
                              integer({"trials"}, "N", "Number of random trials.", "20"),
                              integer({"seed"}, "S", "Seed of the trials.", "1"),
                              text({"capture"}, "KIND",
                                   "The captures: standard (a whole turn standing, as the "
                                   "reference), sweep (a whole turn, any user), partial (half or "
                                   "three quarters of a turn), roam (a short walk), or mixed "
                                   "(sweep, partial and roam in turn). In every one the app "
                                   "started up to 30 m away.",
                                   "standard")
                                  .oneOf({"standard", "sweep", "partial", "roam", "mixed"}),
                              text({"as-built"}, "MIX",
                                   "The sites: none (as designed) or mixed (in each room a wall "
                                   "built 1.5-10 cm off, half the time an element missing, and "
                                   "one or two pieces of clutter).",
                                   "none")
                                  .oneOf({"none", "mixed"})} +
          ransacOptions() +
          std::vector<OptionSpec>{
              number({"feature-epsilon"}, "E", "Approximate feature search tolerance (0: exact).",
                     QString::number(double(defaults.featureSearchEpsilon))),
              text({"peers"}, "LIST",
                   "Peers run on the same inputs: open3d (RANSAC + ICP), fgr, pcl "
                   "(comma-separated)."),
              integer({"peer-trials"}, "N", "Trials also given to the peers.", "3"),
              integer({"memory-trials"}, "N",
                      "Trials also registered by 'plumb register' to measure its memory.", "3"),
              path({"work"}, "DIR", "Folder for the peers' inputs.",
                   QDir::temp().filePath(QStringLiteral("plumb-bench"))),
              flag({"coarse-level-features"},
                   "Coarse stage on the coarse level's own descriptors (the reference method)."),
              flag({"no-edge-aware"},
                   "Correspondences from every point (regular decimation only)."),
              flag({"no-coarse-stage"},
                   "Single-pass RANSAC: the precision stage on every workspace."),
              flag({"whole-building"},
                   "Instead of Plumb's stages: one RANSAC over the whole building as one cloud."),
              flag({"expected-pose-trials"},
                   "Also register each trial near an expected pose: the truth moved within "
                   "--expected-radius and turned within --expected-heading (method 'expected'), "
                   "and moved 2 to 4 times the radius (method 'expected-off', to be refused)."),
              flag({"mesh-captures"},
                   "Also register each trial's sweep as the headset's own mesh of the room "
                   "(method 'mesh': a device's spatial mapping of the same sweep)."),
              number({"expected-radius"}, "M", "The expected pose's radius (m).",
                     QString::number(double(PosePrior{}.radiusM))),
              number({"expected-heading"}, "DEG", "The expected pose's heading span (degrees).",
                     QString::number(double(PosePrior{}.headingDeg))),
              path({"csv"}, "FILE",
                   "Also write the summary to FILE and every trial to FILE with .trials.csv."),
              flag({"icp-ablation"},
                   "Instead: ICP radius schedules from low, medium and high initial errors."),
              jsonFlag(), quietFlag()}};
  return {spec, runBenchCommand};
}

}  // namespace plumb::cli
