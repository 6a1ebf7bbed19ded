#include "core/SimulateJob.h"

#include <QDir>
#include <QFile>

#include "desktop/import/ModelImporter.h"
#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"

namespace plumb {

std::vector<Vec3f> readLookUpTable(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw Error(ErrorCode::FileNotFound, path.toStdString(), "cannot open the ray table");
  const QByteArray bytes = file.readAll();
  const std::size_t count = std::size_t(kLongThrowWidth) * kLongThrowHeight;
  if (std::size_t(bytes.size()) != count * 12)
    throw Error(ErrorCode::Corrupt, path.toStdString(),
                "a Long Throw ray table holds 320 x 288 x 3 float32 values (" +
                    std::to_string(count * 12) + " bytes), not " + std::to_string(bytes.size()));
  std::vector<Vec3f> lut(count);
  for (std::size_t i = 0; i < count; ++i) {
    float v[3];
    std::memcpy(v, bytes.constData() + i * 12, 12);
    lut[i] = Vec3f(v[0], v[1], v[2]);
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
  if (!request.lutPath.isEmpty()) options.lut = readLookUpTable(request.lutPath);
  SimulateOutcome out;
  out.simulation = simulateSweep(model, pack, options, progress);
  progress.update("writing recording", 1.0);
  writeRecording(out.simulation.recording, request.outputFolder.toStdString());
  out.truthPath = QDir(request.outputFolder).filePath(QStringLiteral("truth.json"));
  writeFileAtomically(out.truthPath.toStdString(), out.simulation.truthJson());
  const SimulationTruth& t = out.simulation.truth;
  out.summary = {{"recording", request.outputFolder},
                 {"truth", out.truthPath},
                 {"frames", double(out.simulation.recording.frames.size())},
                 {"workspace", t.workspace},
                 {"workspaceName", QString::fromStdString(t.workspaceName)},
                 {"headingDeg", t.headingDeg},
                 {"clutter", double(t.deviations.clutter.size())},
                 {"removed", double(t.deviations.removed.size())},
                 {"moved", double(t.deviations.moved.size())}};
  return out;
}

}  // namespace plumb
