#include "core/SynthJob.h"

#include <QDir>

#include "desktop/synth/GlbWriter.h"
#include "desktop/synth/TruthWriter.h"
#include "headset/common/Error.h"

namespace plumb {

SynthKind parseSynthKind(const QString& text) {
  if (text == QLatin1String("apartment")) return SynthKind::Apartment;
  if (text == QLatin1String("lab")) return SynthKind::Lab;
  throw Error(ErrorCode::InvalidArgument, {},
              "unknown building kind '" + text.toStdString() + "' (use apartment or lab)");
}

SynthOutcome runSynth(const SynthOptions& options, const QString& folder) {
  if (!QDir().mkpath(folder))
    throw Error(ErrorCode::WriteFailed, folder.toStdString(), "cannot create the folder");
  const SynthBuilding building = synthesizeBuilding(options);
  SynthOutcome out;
  out.modelPath = QDir(folder).filePath(QStringLiteral("model.glb"));
  out.truthPath = QDir(folder).filePath(QStringLiteral("truth.json"));
  writeGlb(building.model, out.modelPath.toStdString());
  writeTruthJson(building, out.truthPath.toStdString());
  out.rooms = building.rooms.size();
  out.elements = building.model.elements.size();
  out.triangles = building.model.mesh.triangles.size();
  return out;
}

}  // namespace plumb
