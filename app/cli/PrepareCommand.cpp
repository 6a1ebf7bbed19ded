#include <QCommandLineParser>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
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

}  // namespace

int prepareCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(
      QStringLiteral("model"),
      QStringLiteral("Building model (.ifc .glb .gltf .fbx .obj .dae .ply .stl .world)."));
  const QCommandLineOption out({QStringLiteral("o"), QStringLiteral("output")},
                               QStringLiteral("Pack file to write (.plumbpack)."),
                               QStringLiteral("PACK"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print a JSON summary."));
  const QCommandLineOption probes(QStringLiteral("export-probes"),
                                  QStringLiteral("Write the probes as CSV (x,y,z,workspace)."),
                                  QStringLiteral("FILE.csv"));
  const QCommandLineOption upAxis(QStringLiteral("up-axis"),
                                  QStringLiteral("Up axis of the model file: auto, y or z."),
                                  QStringLiteral("AXIS"), QStringLiteral("auto"));
  const QCommandLineOption quiet({QStringLiteral("q"), QStringLiteral("quiet")},
                                 QStringLiteral("No progress output."));
  parser.addOptions({out, json, probes, upAxis, quiet});
  for (const ParameterSpec& spec : packParameterSpecs()) {
    QString help = QString::fromUtf8(spec.description);
    if (*spec.unit != '\0') help += QStringLiteral(" (%1)").arg(QString::fromUtf8(spec.unit));
    parser.addOption(QCommandLineOption(QString::fromUtf8(spec.option), help,
                                        QStringLiteral("VALUE"), defaultText(spec)));
  }
  int exitCode = 0;
  if (!parseArguments(parser, arguments, QStringLiteral("Build a registration pack from a model."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    if (parser.positionalArguments().size() != 1 || !parser.isSet(out))
      throw Error(ErrorCode::InvalidArgument, {}, "usage: plumb prepare MODEL -o PACK");
    PrepareRequest request;
    request.modelPath = parser.positionalArguments()[0];
    request.packPath = parser.value(out);
    request.probesCsvPath = parser.value(probes);
    const QString axis = parser.value(upAxis);
    if (axis == QLatin1String("y"))
      request.import.upAxis = UpAxis::Y;
    else if (axis == QLatin1String("z"))
      request.import.upAxis = UpAxis::Z;
    else if (axis != QLatin1String("auto"))
      throw Error(ErrorCode::InvalidArgument, {}, "--up-axis must be auto, y or z");
    for (const ParameterSpec& spec : packParameterSpecs())
      setParameterValue(request.parameters, spec,
                        numberOption(parser, QString::fromUtf8(spec.option)));
    const bool jsonOutput = parser.isSet(json);
    const PrepareOutcome outcome = runPrepare(request, consoleProgress(parser.isSet(quiet)));
    if (jsonOutput)
      printJson(outcome.summary);
    else
      printSummary(outcome, request.packPath);
    return kExitOk;
  });
}

}  // namespace plumb::cli
