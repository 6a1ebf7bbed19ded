#include "core/SimulateJob.h"

#include <QDir>
#include <QFile>

#include <filesystem>

#include "desktop/import/ModelImporter.h"
#include "desktop/sim/AsBuiltVariety.h"
#include "desktop/sim/DeviceMesh.h"
#include "desktop/sim/LongThrowLut.h"
#include "headset/capture/RecordingWriter.h"
#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"
#include "headset/session/SessionLog.h"

namespace plumb {

std::vector<Vec3f> readRayTable(const QString& path) {
  std::vector<Vec3f> lut = readLookUpTable(path.toStdString());
  for (std::size_t i = 0; i < lut.size(); ++i) {
    if (!lut[i].allFinite() || std::fabs(lut[i].norm() - 1.0f) > 1e-3f)
      throw Error(ErrorCode::Corrupt, path.toStdString(),
                  "entry " + std::to_string(i) + " of the ray table is not a unit vector");
  }
  return lut;
}

namespace {

/// The record a headset writes when a session starts: which device and sensor recorded it. A
/// new session: a log left from an earlier one in the folder would describe another capture.
void startSessionLog(const QString& folder) {
  const QString logPath = QDir(folder).filePath(QString::fromLatin1(kSessionLogName));
  QFile::remove(logPath);
  SessionLogWriter log(logPath.toStdString());
  log.append({{"type", "session"},
              {"device", "HoloLens 2 (simulated by plumb simulate)"},
              {"sensor", "Depth Long Throw"}});
}

/// A walk written frame by frame into the request's folder, with its truth.
SimulateOutcome runWalk(const SimulateRequest& request, const Model& model, const Pack& pack,
                        const Progress& progress) {
  if (!request.deviationsPath.isEmpty() || request.randomAsBuilt)
    throw Error(ErrorCode::InvalidArgument, request.packPath.toStdString(),
                "a walk draws its own as-built site in every room it enters: no deviation spec "
                "or --random-as-built with --walk");
  WalkOptions options = request.walkOptions;
  options.noise = request.options.noise;
  if (!request.lutPath.isEmpty()) options.lut = readRayTable(request.lutPath);
  SimulateOutcome out;
  out.walk = writeSimulatedWalk(model, pack, options, request.outputFolder, progress);
  out.frames = out.walk->framePoses.size();
  startSessionLog(request.outputFolder);
  out.truthPath = QDir(request.outputFolder).filePath(QStringLiteral("truth.json"));
  const WalkTruth& t = *out.walk;
  out.summary = {{"recording", request.outputFolder},
                 {"capture", request.asMesh ? "mesh" : "depth"},
                 {"truth", out.truthPath},
                 {"frames", double(out.frames)},
                 {"walk", true},
                 {"lengthM", t.route.lengthM},
                 {"rooms", double(t.route.rooms.size())},
                 {"jumps", double(t.jumps.size())},
                 {"driftPercent", t.driftPercent},
                 {"endDriftM", t.endDriftM},
                 {"openDoors", double(t.route.openDoors.size())},
                 {"clutter", double(t.deviations.clutter.size())},
                 {"removed", double(t.deviations.removed.size())},
                 {"moved", double(t.deviations.moved.size())}};
  return out;
}

}  // namespace

WalkTruth writeSimulatedWalk(const Model& model, const Pack& pack, const WalkOptions& options,
                             const QString& folder, const Progress& progress) {
  const std::string path = folder.toStdString();
  const bool folderWasThere = std::filesystem::exists(path);
  try {
    RecordingWriter writer(path, options.lut.empty() ? syntheticLongThrowLut() : options.lut,
                           simulatedRigToCamera());
    WalkTruth truth = simulateWalk(model, pack, options, writer, progress);
    progress.update("writing recording", 1.0);
    writer.finish();
    writeFileAtomically(QDir(folder).filePath(QStringLiteral("truth.json")).toStdString(),
                        truth.json(pack));
    return truth;
  } catch (...) {
    std::error_code ec;
    if (!folderWasThere) std::filesystem::remove(path, ec);  // only when left empty
    throw;
  }
}

SimulateOutcome runSimulate(const SimulateRequest& request, const Progress& progress) {
  progress.update("reading model", 0.0);
  const Model model = importModel(request.modelPath.toStdString(), ImportOptions{}, progress);
  const Pack pack = readPackFile(request.packPath.toStdString());
  if (request.walk) return runWalk(request, model, pack, progress);
  SimulationOptions options = request.options;
  if (!request.deviationsPath.isEmpty())
    options.deviations = readDeviationSpec(request.deviationsPath.toStdString());
  if (request.randomAsBuilt) {
    if (!request.deviationsPath.isEmpty())
      throw Error(ErrorCode::InvalidArgument, request.deviationsPath.toStdString(),
                  "a deviation spec and a random as-built site exclude each other");
    if (options.workspace < 0 || options.workspace >= int(pack.workspaces.size()))
      throw Error(ErrorCode::InvalidArgument, request.packPath.toStdString(),
                  "a random as-built site is drawn for a room: give --room, one of the pack's " +
                      std::to_string(pack.workspaces.size()) + " workspaces");
    options.deviations = drawAsBuilt(model, pack, std::size_t(options.workspace), options.seed);
  }
  if (!request.lutPath.isEmpty()) options.lut = readRayTable(request.lutPath);
  if (request.renderMarkers) options.pvMarkers = pack.markers;
  SimulateOutcome out;
  out.simulation = simulateSweep(model, pack, options, progress);
  progress.update("writing recording", 1.0);
  if (request.asMesh) {
    QDir().mkpath(request.outputFolder);
    writeMeshCapture(request.outputFolder.toStdString(), deviceMeshOf(out.simulation.recording),
                     sensorPathOf(out.simulation.recording));
  } else {
    writeRecording(out.simulation.recording, request.outputFolder.toStdString());
  }
  if (out.simulation.pv && !request.asMesh)
    writePvStream(request.outputFolder.toStdString(), "plumb-simulated", *out.simulation.pv,
                  out.simulation.pvGrey);
  startSessionLog(request.outputFolder);
  out.frames = out.simulation.recording.frames.size();
  out.truthPath = QDir(request.outputFolder).filePath(QStringLiteral("truth.json"));
  writeFileAtomically(out.truthPath.toStdString(), out.simulation.truthJson());
  const SimulationTruth& t = out.simulation.truth;
  out.summary = {{"recording", request.outputFolder},
                 {"capture", request.asMesh ? "mesh" : "depth"},
                 {"truth", out.truthPath},
                 {"frames", double(out.simulation.recording.frames.size())},
                 {"pvFrames", out.simulation.pv ? double(out.simulation.pv->frames.size()) : 0.0},
                 {"workspace", t.workspace},
                 {"workspaceName", QString::fromStdString(t.workspaceName)},
                 {"headingDeg", t.headingDeg},
                 {"clutter", double(t.deviations.clutter.size())},
                 {"removed", double(t.deviations.removed.size())},
                 {"moved", double(t.deviations.moved.size())}};
  return out;
}

}  // namespace plumb
