#include "core/SimulateJob.h"

#include <QDir>
#include <QFile>

#include "desktop/import/ModelImporter.h"
#include "desktop/sim/AsBuiltVariety.h"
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

SimulateOutcome runSimulate(const SimulateRequest& request, const Progress& progress) {
  progress.update("reading model", 0.0);
  const Model model = importModel(request.modelPath.toStdString(), ImportOptions{}, progress);
  const Pack pack = readPackFile(request.packPath.toStdString());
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
  writeRecording(out.simulation.recording, request.outputFolder.toStdString());
  if (out.simulation.pv)
    writePvStream(request.outputFolder.toStdString(), "plumb-simulated", *out.simulation.pv,
                  out.simulation.pvGrey);
  {
    // The record a headset writes when a session starts: which device and sensor recorded it.
    // A new session: a log left from an earlier one in the folder would describe another sweep.
    const QString logPath =
        QDir(request.outputFolder).filePath(QString::fromLatin1(kSessionLogName));
    QFile::remove(logPath);
    SessionLogWriter log(logPath.toStdString());
    log.append({{"type", "session"},
                {"device", "HoloLens 2 (simulated by plumb simulate)"},
                {"sensor", "Depth Long Throw"}});
  }
  out.truthPath = QDir(request.outputFolder).filePath(QStringLiteral("truth.json"));
  writeFileAtomically(out.truthPath.toStdString(), out.simulation.truthJson());
  const SimulationTruth& t = out.simulation.truth;
  out.summary = {{"recording", request.outputFolder},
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
