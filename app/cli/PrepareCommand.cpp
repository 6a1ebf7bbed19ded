#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/ParameterCatalog.h"
#include "core/PrepareJob.h"

namespace plumb::cli {
namespace {

QString defaultText(const ParameterSpec& spec) {
  return QString::number(parameterValue(PackParameters{}, spec), 'g', 10);
}

void printSummary(const PrepareOutcome& outcome, const QString& packPath) {
  const QJsonObject& s = outcome.summary;
  const QJsonObject points = s.value(QStringLiteral("pointsPerLevel")).toObject();
  printLine(QStringLiteral("Workspaces: %1   probes: %2 of %3 candidates")
                .arg(s.value(QStringLiteral("workspaceCount")).toInt())
                .arg(s.value(QStringLiteral("probeCount")).toInt())
                .arg(s.value(QStringLiteral("probeCandidates")).toInt()));
  printLine(QStringLiteral("Points: base %1, fine %2, coarse %3")
                .arg(points.value(QStringLiteral("base")).toInt())
                .arg(points.value(QStringLiteral("fine")).toInt())
                .arg(points.value(QStringLiteral("coarse")).toInt()));
  printLine(QStringLiteral("Rays: %1 (%2 M rays/s)")
                .arg(qint64(outcome.preparation.raysCast))
                .arg(outcome.preparation.raysPerSecond() / 1e6, 0, 'f', 1));
  QString stages;
  for (const StageTime& st : outcome.preparation.stages)
    stages += QStringLiteral("%1 %2 s, ")
                  .arg(QString::fromStdString(st.stage))
                  .arg(st.seconds, 0, 'f', 2);
  printLine(
      QStringLiteral("Stages: %1total %2 s").arg(stages).arg(outcome.totalSeconds, 0, 'f', 2));
  for (const std::string& w : outcome.warnings)
    printLine(QStringLiteral("Warning: %1").arg(QString::fromStdString(w)));
  printLine(QStringLiteral("Pack: %1 (%2 MB, sha256 %3)")
                .arg(packPath)
                .arg(double(outcome.packBytes) / 1e6, 0, 'f', 1)
                .arg(QString::fromStdString(outcome.contentSha256).left(16)));
}

UpAxis upAxis(const QString& axis) {
  if (axis == QLatin1String("y")) return UpAxis::Y;
  if (axis == QLatin1String("z")) return UpAxis::Z;
  return UpAxis::Auto;
}

// The pack parameters' options, from the catalogue Plumb Studio's form is built from too.
std::vector<OptionSpec> catalogOptions() {
  std::vector<OptionSpec> options;
  for (const ParameterSpec& spec : packParameterSpecs()) {
    QString help = QString::fromUtf8(spec.description);
    if (*spec.unit != '\0') help += QStringLiteral(" (%1)").arg(QString::fromUtf8(spec.unit));
    options.push_back(number({spec.option}, "VALUE", help, defaultText(spec)));
  }
  return options;
}

int runPrepareCommand(const Arguments& args) {
  PrepareRequest request;
  request.modelPath = args.positional(0);
  request.packPath = args.text("output");
  request.probesCsvPath = args.text("export-probes");
  request.import.upAxis = upAxis(args.text("up-axis"));
  for (const ParameterSpec& spec : packParameterSpecs())
    asUsage([&] { setParameterValue(request.parameters, spec, args.number(spec.option)); });
  const PrepareOutcome outcome = runPrepare(request, consoleProgress(args.isSet("quiet")));
  return printOutcome(args, outcome.summary, [&] { printSummary(outcome, request.packPath); });
}

}  // namespace

Command prepareCommand() {
  CommandSpec spec{
      "prepare",
      "Build a registration pack from a building model.",
      {{"MODEL", "Building model (.ifc .glb .gltf .fbx .obj .dae .ply .stl .world)."}},
      std::vector<OptionSpec>{
          outputOption("PACK", "Pack file to write (.plumbpack)."),
          jsonFlag("Print a JSON summary."),
          path({"export-probes"}, "FILE.csv", "Write the probes as CSV (x,y,z,workspace)."),
          text({"up-axis"}, "AXIS", "Up axis of the model file: auto, y or z.", "auto")
              .oneOf({"auto", "y", "z"}),
          quietFlag()} +
          catalogOptions()};
  return {spec, runPrepareCommand};
}

}  // namespace plumb::cli
