#include "core/PrepareJob.h"

#include <QFileInfo>
#include <QJsonArray>
#include <chrono>
#include <cstdio>

#include "desktop/pack/PackWriter.h"
#include "desktop/prep/SitePreparer.h"
#include "headset/common/AtomicFile.h"

namespace plumb {

void writeProbesCsv(const SitePreparation& preparation, const Vec3d& origin, const QString& path) {
  std::string csv = "x,y,z,workspace\n";
  const ProbeField& field = preparation.probes;
  char line[128];
  for (std::size_t i = 0; i < field.positions.size(); ++i) {
    const Vec3d p = origin + field.positions[i].cast<double>();
    std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%d\n", p.x(), p.y(), p.z(),
                  preparation.workspaceOfProbe[i]);
    csv += line;
  }
  writeFileAtomically(path.toStdString(), csv);
}

namespace {

using Clock = std::chrono::steady_clock;

/// The preparation (already run) written as a pack, with the summary.
PrepareOutcome writePrepared(PrepareOutcome outcome, const Model& model,
                             const PrepareRequest& request, Clock::time_point start,
                             const Progress& progress) {
  SitePreparation& prep = outcome.preparation;
  prep.pack.createdBy = std::string("plumb ") + PLUMB_VERSION_STRING;

  progress.update("writing pack", 0.0);
  const auto writeStart = Clock::now();
  std::string bytes;
  outcome.contentSha256 = serializePack(prep.pack, bytes);
  progress.throwIfCancelled();
  writeFileAtomically(request.packPath.toStdString(), bytes);
  outcome.packBytes = bytes.size();
  if (!request.probesCsvPath.isEmpty()) writeProbesCsv(prep, model.origin, request.probesCsvPath);
  prep.stages.push_back(
      {"write", std::chrono::duration<double>(Clock::now() - writeStart).count()});
  outcome.totalSeconds = std::chrono::duration<double>(Clock::now() - start).count();

  QJsonObject seconds;
  for (const StageTime& s : prep.stages) seconds.insert(QString::fromStdString(s.stage), s.seconds);
  seconds.insert(QStringLiteral("total"), outcome.totalSeconds);
  std::size_t points[kPackLevelCount] = {0, 0, 0};
  std::size_t probes = 0;
  QJsonArray workspaces;
  for (const PackWorkspace& ws : prep.pack.workspaces) {
    probes += ws.probes.size();
    for (int l = 0; l < kPackLevelCount; ++l) points[l] += ws.levels[std::size_t(l)].points.size();
    QJsonArray spaces;
    for (const PackSpaceLink& s : ws.spaces) spaces.append(QString::fromStdString(s.globalId));
    workspaces.append(QJsonObject{{"name", QString::fromStdString(ws.name)},
                                  {"probes", double(ws.probes.size())},
                                  {"spaces", spaces}});
  }
  QJsonArray warnings;
  for (const std::string& w : outcome.warnings) warnings.append(QString::fromStdString(w));
  outcome.summary = QJsonObject{
      {"model", request.modelPath},
      {"pack", request.packPath},
      {"packBytes", double(outcome.packBytes)},
      {"contentSha256", QString::fromStdString(outcome.contentSha256)},
      {"workspaceCount", double(prep.pack.workspaces.size())},
      {"probeCount", double(probes)},
      {"probeCandidates", double(prep.probes.positions.size())},
      {"cells", QJsonObject{{"total", double(prep.probes.cellsTotal)},
                            {"kept", double(prep.probes.cellsKept)}}},
      {"pointsPerLevel", QJsonObject{{"base", double(points[0])},
                                     {"fine", double(points[1])},
                                     {"coarse", double(points[2])}}},
      {"sightLines", QJsonObject{{"tested", double(prep.sightLinesTested)},
                                 {"visible", double(prep.sightLinesVisible)}}},
      {"secondsPerStage", seconds},
      {"raysCast", double(prep.raysCast)},
      {"raysPerSecond", prep.raysPerSecond()},
      {"workspaces", workspaces},
      {"warnings", warnings},
  };
  return outcome;
}

}  // namespace

PrepareOutcome runPrepare(const PrepareRequest& request, const Progress& progress) {
  const auto start = Clock::now();
  PrepareOutcome outcome;
  const Model model = importModel(request.modelPath.toStdString(), request.import, progress);
  const double importSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  outcome.warnings = model.warnings;
  outcome.preparation = prepareSite(model, request.parameters, progress);
  outcome.preparation.stages.insert(outcome.preparation.stages.begin(),
                                    StageTime{"import", importSeconds});
  return writePrepared(std::move(outcome), model, request, start, progress);
}

PrepareOutcome runPrepare(const PrepareRequest& request, SitePreparer& preparer,
                          const Progress& progress) {
  const auto start = Clock::now();
  PrepareOutcome outcome;
  outcome.warnings = preparer.model().warnings;
  outcome.preparation = preparer.prepare(request.parameters, progress);
  return writePrepared(std::move(outcome), preparer.model(), request, start, progress);
}

}  // namespace plumb
