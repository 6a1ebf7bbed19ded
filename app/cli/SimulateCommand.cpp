#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/CommonOptions.h"
#include "core/SimulateJob.h"

namespace plumb::cli {
namespace {

int runSimulateCommand(const Arguments& args) {
  SimulateRequest request;
  request.modelPath = args.text("model");
  request.packPath = args.text("pack");
  request.deviationsPath = args.text("deviations");
  request.randomAsBuilt = args.isSet("random-as-built");
  request.lutPath = args.text("lut");
  request.outputFolder = args.text("output");
  request.renderMarkers = !args.isSet("no-pv");
  request.options.seed = args.count("seed");
  if (args.isSet("room")) {
    request.options.workspace = args.integer("room");
  } else {
    const std::vector<double> pose = args.numbers("pose", 4);
    request.options.standingBim = Vec3d(pose[0], pose[1], pose[2]);
    request.options.headingDeg = pose[3];
  }
  if (args.isSet("heading")) request.options.headingDeg = args.number("heading");
  const SimulateOutcome outcome = runSimulate(request, consoleProgress(args.isSet("quiet")));
  return printOutcome(args, outcome.summary, [&] {
    printLine(QStringLiteral("Recording: %1 (%2 frames)")
                  .arg(request.outputFolder)
                  .arg(outcome.simulation.recording.frames.size()));
    printLine(QStringLiteral("Truth: %1").arg(outcome.truthPath));
  });
}

}  // namespace

Command simulateCommand() {
  CommandSpec spec{
      "simulate",
      "Simulate a HoloLens 2 Long Throw sweep as a StreamRecorder recording.",
      {},
      {modelOption("Building model (the as-designed BIM)."),
       packOption("Pack of the model (its workspaces give the rooms)."),
       integer({"room"}, "ID", "Workspace index to stand in."),
       text({"pose"}, "X,Y,Z,H",
            "Standing point and first gaze heading in the BIM frame: x,y,z,headingDeg (z at floor "
            "level)."),
       number({"heading"}, "DEG",
              "First gaze heading in degrees (BIM frame, from +X, counter-clockwise); random by "
              "default."),
       path({"deviations"}, "FILE", "Deviation spec (JSON): clutter, removed and moved elements."),
       flag({"random-as-built"},
            "A site that differs from the model, drawn from the seed for the room (--room): one "
            "wall built 1.5 to 10 cm off, half the time a small element missing, one or two "
            "pieces of clutter. truth.json lists them."),
       path({"lut"}, "FILE",
            "A real 'Depth Long Throw_lut.bin' instead of the synthetic ray table."),
       integer({"seed"}, "S", "Random seed (standing point, heading, noise).", "1"),
       outputOption("DIR", "Recording folder to write."), jsonFlag("Print a JSON summary."),
       quietFlag(),
       flag({"no-pv"}, "Write no PV stream, even when the pack's markers are in view.")},
      {{"room"}, {"pose"}}};
  return {spec, runSimulateCommand};
}

}  // namespace plumb::cli
