#pragma once
// `plumb review` as a function: a recorded session registered with the engine, then its capture
// compared with the model element by element (see desktop/deviation/ElementReview.h).

#include <QJsonObject>
#include <QString>
#include <optional>
#include <string>
#include <vector>

#include "core/RegisterJob.h"
#include "desktop/deviation/ElementReview.h"
#include "desktop/model/Model.h"

namespace plumb {

struct ReviewRequest {
  QString modelPath;
  RegisterRequest registration;  ///< Pack, session, engine options.
  ReviewOptions review;
  /// Manual alignment: this T_bim_from_world instead of the engine's (which still fuses the
  /// scan). With `recordManualPose` it is appended to the session's log as a registration
  /// record of method "manual".
  std::optional<Eigen::Matrix4d> manualPose;
  bool recordManualPose = false;
  /// Manual alignment in this room (pack workspace), picked by the user when the engine could
  /// not register: without manualPose, the scan is set level in the room's middle (its centroid
  /// on the room's probes', no turn) for the user to nudge; the live feedback (the outcome's
  /// keptBase) is that room's.
  std::optional<int> manualRoom;
  /// The desktop's registration confirms the one the session recorded within these.
  double agreeTranslationM = 0.02;
  double agreeRotationDeg = 0.5;
};

struct ReviewOutcome {
  Model model;
  RegisterOutcome registration;
  ReviewOptions options;                      ///< What the elements were judged with.
  std::vector<ElementReview> elements;        ///< Indexed like model.elements.
  std::vector<UnexpectedCluster> unexpected;  ///< Mesh frame (add model.origin for BIM).
  PoseUncertainty registrationUncertainty;
  std::vector<Vec3f> points;               ///< The capture, registered, mesh frame.
  std::vector<Vec3f> viewpoints;           ///< The sensor position that saw each, mesh frame.
  std::vector<PointDeviation> deviations;  ///< Per point.
  Vec3f sensorCentre = Vec3f::Zero();      ///< Mean sensor position, mesh frame.
  std::string sessionStarted;              ///< From the session log, ISO 8601; may be empty.
  std::string device;                      ///< From the session log; may be empty.
  QJsonObject summary;                     ///< What `plumb review --json` prints.
  /// A walk's review (WalkReviewJob.h): per model element, the workspaces it was seen from,
  /// in the order the walk first saw it from each, indices into roomNames. Empty for a sweep.
  std::vector<std::vector<int>> elementRooms;
  std::vector<std::string> roomNames;  ///< The pack's workspace names, by index.
  std::vector<int> roomsVisited;       ///< A walk's workspaces, in the order it entered them.
};

/// Throws Error when the session does not register (deviations need a confident pose). When
/// the session has a log, its last recorded registration is compared with the desktop's
/// (summary "recorded": the difference and whether it agrees).
ReviewOutcome runReview(const ReviewRequest& request, const Progress& progress);

/// The review's part after the pose: `fused` (world frame) placed by `T_bim_from_world` into
/// the mesh frame and compared with `out.model` element by element; fills the outcome's
/// options, elements, unexpected, registrationUncertainty, points, viewpoints, deviations and
/// sensorCentre.
void reviewPlacedCapture(ReviewOutcome& out, const FusedScan& fused,
                         const Eigen::Matrix4d& T_bim_from_world, const ReviewOptions& options,
                         const Progress& progress);

/// The summary's findings: every element in view (with "seenFrom" for a walk), the counts by
/// status, the flagged elements, the unexpected objects, the tolerances and the uncertainty.
QJsonObject reviewSummaryJson(const ReviewOutcome& out);

/// `pose` (T_bim_from_world) moved by hand in the BIM frame: turned about `pivot` (BIM frame)
/// by `yawDeg` about the vertical, after `pitchDeg` about BIM X and `rollDeg` about BIM Y (6 DoF;
/// both 0 for the usual yaw-only alignment), then shifted by `translationM`.
Eigen::Matrix4d nudgedPose(const Eigen::Matrix4d& pose, const Vec3d& translationM, double yawDeg,
                           const Vec3d& pivot, double pitchDeg = 0, double rollDeg = 0);

/// The deviation points that belong to an element as a PLY (see exportDeviationPly).
void writeReviewPly(const std::string& path, const ReviewOutcome& review,
                    const std::string& comment);

/// One row per element in view: GlobalId, type, name, storey, every figure with its unit in
/// the header, status, and for a walk the rooms it was seen from (seen_from, joined by "; ").
std::string elementReviewCsv(const ReviewOutcome& review);

/// The rooms a walk saw element `e` from, joined by "; " (empty for a sweep).
std::string seenFrom(const ReviewOutcome& review, std::size_t e);

/// Whether an element was in the sensor's view at all (rows of the CSV, entries of the JSON).
bool inView(const ElementReview& review);

}  // namespace plumb
