#include <QCommandLineParser>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "core/SynthJob.h"

namespace plumb::cli {

int synthCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.addPositionalArgument(QStringLiteral("kind"), QStringLiteral("apartment or lab"));
  const QCommandLineOption out({QStringLiteral("o"), QStringLiteral("output")},
                               QStringLiteral("Folder to write model.glb and truth.json into."),
                               QStringLiteral("DIR"));
  const QCommandLineOption rooms(
      QStringLiteral("rooms"), QStringLiteral("Rooms, corridors included (apartment 94, lab 16)."),
      QStringLiteral("N"), QStringLiteral("0"));
  const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."),
                                QStringLiteral("S"), QStringLiteral("1"));
  const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print a JSON summary."));
  parser.addOptions({out, rooms, seed, json});
  int exitCode = 0;
  if (!parseArguments(parser, arguments, QStringLiteral("Generate a synthetic building."),
                      exitCode))
    return exitCode;
  return runGuarded([&] {
    if (parser.positionalArguments().size() != 1 || !parser.isSet(out))
      throw Error(ErrorCode::InvalidArgument, {}, "usage: plumb synth apartment|lab -o DIR");
    SynthOptions options;
    options.kind = parseSynthKind(parser.positionalArguments()[0]);
    options.rooms = int(numberOption(parser, QStringLiteral("rooms")));
    options.seed = std::uint64_t(numberOption(parser, QStringLiteral("seed")));
    const SynthOutcome outcome = runSynth(options, parser.value(out));
    if (parser.isSet(json)) {
      printJson(QJsonObject{{"model", outcome.modelPath},
                            {"truth", outcome.truthPath},
                            {"rooms", double(outcome.rooms)},
                            {"elements", double(outcome.elements)},
                            {"triangles", double(outcome.triangles)}});
    } else {
      printLine(QStringLiteral("Generated %1 rooms, %2 elements, %3 triangles.")
                    .arg(outcome.rooms)
                    .arg(outcome.elements)
                    .arg(outcome.triangles));
      printLine(QStringLiteral("Model: %1").arg(outcome.modelPath));
      printLine(QStringLiteral("Truth: %1").arg(outcome.truthPath));
    }
    return kExitOk;
  });
}

}  // namespace plumb::cli
