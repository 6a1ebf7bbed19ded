#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>
#include <cstdio>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/RegistrationBench.h"

namespace plumb::cli {

int benchCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("what"), QStringLiteral("registration"));
  const QCommandLineOption pack(QStringLiteral("pack"), QStringLiteral("Pack of the site."),
                                QStringLiteral("PACK"));
  const QCommandLineOption model(
      QStringLiteral("model"),
      QStringLiteral("Model the pack was made from (the simulated as-built)."),
      QStringLiteral("MODEL"));
  const QCommandLineOption trials(QStringLiteral("trials"),
                                  QStringLiteral("Number of random trials."), QStringLiteral("N"),
                                  QStringLiteral("20"));
  const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Seed of the trials."),
                                QStringLiteral("S"), QStringLiteral("1"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  const RegistrationOptions defaults;
  const QCommandLineOption coarse(QStringLiteral("coarse-iterations"),
                                  QStringLiteral("RANSAC iterations per workspace, coarse stage."),
                                  QStringLiteral("N"), QString::number(defaults.coarseIterations));
  const QCommandLineOption fine(QStringLiteral("fine-iterations"),
                                QStringLiteral("RANSAC iterations per candidate, precision stage."),
                                QStringLiteral("N"), QString::number(defaults.fineIterations));
  const QCommandLineOption candidates(
      QStringLiteral("candidates"), QStringLiteral("Workspaces passed to the precision stage."),
      QStringLiteral("N"), QString::number(defaults.fineCandidates));
  const QCommandLineOption epsilon(
      QStringLiteral("feature-epsilon"),
      QStringLiteral("Approximate feature search tolerance (0: exact)."), QStringLiteral("E"),
      QString::number(double(defaults.featureSearchEpsilon)));
  const QCommandLineOption coarseLevel(
      QStringLiteral("coarse-level-features"),
      QStringLiteral("Coarse stage on the coarse level's own descriptors (the reference method)."));
  const QCommandLineOption noEdges(
      QStringLiteral("no-edge-aware"),
      QStringLiteral("Correspondences from every point (regular decimation only)."));
  parser.addOptions({pack, model, trials, seed, json, quiet, coarse, fine, candidates, epsilon,
                     coarseLevel, noEdges});
  int exitCode = 0;
  if (!parseArguments(parser, arguments,
                      QStringLiteral("Benchmark registration on simulated sweeps."), exitCode))
    return exitCode;
  return runGuarded([&] {
    if (parser.positionalArguments() != QStringList{QStringLiteral("registration")} ||
        !parser.isSet(pack) || !parser.isSet(model))
      throw Error(ErrorCode::InvalidArgument, {},
                  "usage: plumb bench registration --pack PACK --model MODEL --trials N");
    RegistrationBenchRequest request;
    request.packPath = parser.value(pack);
    request.modelPath = parser.value(model);
    request.trials = int(numberOption(parser, QStringLiteral("trials")));
    request.seed = std::uint64_t(numberOption(parser, QStringLiteral("seed")));
    request.options.coarseIterations =
        int(numberOption(parser, QStringLiteral("coarse-iterations")));
    request.options.fineIterations = int(numberOption(parser, QStringLiteral("fine-iterations")));
    request.options.fineCandidates = int(numberOption(parser, QStringLiteral("candidates")));
    request.options.coarseFromFineFeatures = !parser.isSet(coarseLevel);
    request.options.edgeAware = !parser.isSet(noEdges);
    request.options.featureSearchEpsilon =
        float(numberOption(parser, QStringLiteral("feature-epsilon")));
    const MethodSummary plumb =
        runRegistrationTrials(request, consoleProgress(parser.isSet(quiet)));
    const QJsonObject summary = plumb.json();
    if (parser.isSet(json)) {
      printJson(QJsonObject{{"methods", QJsonObject{{"plumb", summary}}}});
      return kExitOk;
    }
    std::printf("%-8s %7s %9s %10s %10s %10s %10s %9s %9s %8s\n", "method", "trials", "success",
                "false-conf", "med t cm", "p95 t cm", "med r deg", "med ms", "p95 ms", "RSS MB");
    std::printf("%-8s %7.0f %8.1f%% %9.1f%% %10.2f %10.2f %10.3f %9.0f %9.0f %8.0f\n", "plumb",
                summary[QStringLiteral("trials")].toDouble(),
                100 * summary[QStringLiteral("success_rate")].toDouble(),
                100 * summary[QStringLiteral("false_confident_rate")].toDouble(),
                100 * summary[QStringLiteral("median_t_err_m")].toDouble(),
                100 * summary[QStringLiteral("p95_t_err_m")].toDouble(),
                summary[QStringLiteral("median_r_err_deg")].toDouble(),
                summary[QStringLiteral("median_ms")].toDouble(),
                summary[QStringLiteral("p95_ms")].toDouble(),
                summary[QStringLiteral("peak_rss_mb")].toDouble());
    return kExitOk;
  });
}

}  // namespace plumb::cli
