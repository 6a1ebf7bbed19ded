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
  request.asMesh = args.isSet("as-mesh");
  request.options.seed = args.count("seed");
  if (args.isSet("walk")) {
    request.walk = true;
    WalkOptions& walk = request.walkOptions;
    walk.seed = request.options.seed;
    walk.route.seed = request.options.seed;
    walk.route.minLengthM = args.number("walk-length");
    walk.route.minRooms = args.integer("walk-rooms");
    walk.motion.frameRateHz = args.number("walk-fps");
    walk.drift.jumpsPer100M = args.number("jumps-per-100m");
    if (args.isSet("drift")) walk.drift.driftPercent = args.number("drift");
    walk.asBuilt = !args.isSet("as-designed");
  } else if (args.isSet("room")) {
    request.options.workspace = args.integer("room");
  } else {
    const std::vector<double> pose = args.numbers("pose", 4);
    request.options.standingBim = Vec3d(pose[0], pose[1], pose[2]);
    request.options.headingDeg = pose[3];
  }
  if (args.isSet("heading")) request.options.headingDeg = args.number("heading");
  const SimulateOutcome outcome = runSimulate(request, consoleProgress(args.isSet("quiet")));
  return printOutcome(args, outcome.summary, [&] {
    printLine(
        QStringLiteral("%1: %2 (%3 frames)")
            .arg(request.asMesh ? QStringLiteral("Mesh capture") : QStringLiteral("Recording"))
            .arg(request.outputFolder)
            .arg(outcome.frames));
    if (outcome.walk)
      printLine(QStringLiteral("Walk: %1 m through %2 rooms, %3 tracking jumps, drift %4 %")
                    .arg(outcome.walk->route.lengthM, 0, 'f', 1)
                    .arg(outcome.walk->route.rooms.size())
                    .arg(outcome.walk->jumps.size())
                    .arg(outcome.walk->driftPercent, 0, 'f', 2));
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
       outputOption("DIR", "Recording folder to write."),
       jsonFlag("Print a JSON summary."),
       quietFlag(),
       flag({"no-pv"}, "Write no PV stream, even when the pack's markers are in view."),
       flag({"as-mesh"},
            "Write the sweep as the headset's own mesh of the room (mesh.ply and mesh_path.txt, "
            "as a device's spatial mapping: 5 cm cells, smoothed, 5 % in holes, a second behind "
            "the depth) instead of its depth frames."),
       flag({"walk"},
            "A walkthrough instead of a sweep: from a room through the doors into room after "
            "room, with tracking that drifts and jumps. truth.json gives every frame's pose "
            "(framePoses)."),
       number({"walk-length"}, "METRES", "The walk's least length.", "50"),
       integer({"walk-rooms"}, "N", "The least number of rooms the walk enters.", "8"),
       number({"walk-fps"}, "HZ", "Depth frames a second on the walk (1 to 5).", "5"),
       number({"drift"}, "PERCENT",
              "Tracking drift as a share of the distance walked; drawn from 0.3 to 1.3 by "
              "default."),
       number({"jumps-per-100m"}, "N", "Tracking lost and found again, on average.", "1"),
       flag({"as-designed"},
            "The walk's site is as designed: no wall built off, nothing missing, no clutter.")},
      {{"room"}, {"pose"}, {"walk"}}};
  return {spec, runSimulateCommand};
}

}  // namespace plumb::cli
