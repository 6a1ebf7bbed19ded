#pragma once
// `plumb prepare` as a function: model in, pack out, with a summary. Plumb Studio's pack
// builder runs the same function in a worker thread.

#include <QJsonObject>
#include <QString>

#include "desktop/import/ModelImporter.h"
#include "desktop/prep/SitePreparation.h"

namespace plumb {

class SitePreparer;

struct PrepareRequest {
  QString modelPath;
  QString packPath;
  QString probesCsvPath;  ///< Empty: no CSV.
  ImportOptions import;
  PackParameters parameters;
};

struct PrepareOutcome {
  SitePreparation preparation;
  std::vector<std::string> warnings;
  std::string contentSha256;
  std::uint64_t packBytes = 0;
  double totalSeconds = 0;
  QJsonObject summary;  ///< What `plumb prepare --json` prints.
};

/// Imports, prepares and writes the pack (and the probes CSV). Nothing is written when it
/// throws (Error, including Cancelled).
PrepareOutcome runPrepare(const PrepareRequest& request, const Progress& progress);

/// The same with the model already open in `preparer` (request.modelPath only names it): the
/// stages whose parameters did not change since its last run are not recomputed.
PrepareOutcome runPrepare(const PrepareRequest& request, SitePreparer& preparer,
                          const Progress& progress);

/// Writes "x,y,z,workspace" per candidate probe, BIM frame, -1 for discarded probes.
void writeProbesCsv(const SitePreparation& preparation, const Vec3d& origin, const QString& path);

}  // namespace plumb
