#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/SynthJob.h"

namespace plumb::cli {
namespace {

int runSynthCommand(const Arguments& args) {
  SynthOptions options;
  options.kind = asUsage([&] { return parseSynthKind(args.positional(0)); });
  options.rooms = args.integer("rooms");
  options.seed = args.count("seed");
  const SynthOutcome outcome = runSynth(options, args.text("output"));
  const QJsonObject summary{{"model", outcome.modelPath},
                            {"truth", outcome.truthPath},
                            {"rooms", double(outcome.rooms)},
                            {"elements", double(outcome.elements)},
                            {"triangles", double(outcome.triangles)}};
  return printOutcome(args, summary, [&] {
    printLine(QStringLiteral("Generated %1 rooms, %2 elements, %3 triangles.")
                  .arg(outcome.rooms)
                  .arg(outcome.elements)
                  .arg(outcome.triangles));
    printLine(QStringLiteral("Model: %1").arg(outcome.modelPath));
    printLine(QStringLiteral("Truth: %1").arg(outcome.truthPath));
  });
}

}  // namespace

Command synthCommand() {
  CommandSpec spec{
      "synth",
      "Generate a synthetic building (model.glb + truth.json).",
      {{"apartment|lab", "The kind of building."}},
      {outputOption("DIR", "Folder to write model.glb and truth.json into."),
       integer({"rooms"}, "N", "Rooms, corridors included (apartment 94, lab 16).", "0"),
       integer({"seed"}, "S", "Random seed.", "1"), jsonFlag("Print a JSON summary.")}};
  return {spec, runSynthCommand};
}

}  // namespace plumb::cli
