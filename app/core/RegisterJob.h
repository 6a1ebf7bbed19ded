#pragma once
// `plumb register` as a function: a recorded (or simulated) sweep against a pack. The headset
// service and Plumb Studio's replay call the same engine functions.

#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <memory>
#include <optional>

#include "headset/capture/Recording.h"
#include "headset/capture/ScanFusion.h"
#include "headset/registration/Registration.h"
#include "headset/registration/RegistrationFrames.h"

namespace plumb {

struct RegisterRequest {
  QString packPath;
  QString sessionFolder;
  RegistrationOptions options;
  /// Search this workspace only: its index or its name as the pack lists it (empty: every
  /// workspace). Joins options.prior.
  QString workspace;
  /// The room the user is near (an index or a name): among twin rooms, the answer. Joins
  /// options.prior.near.
  QString near;
  FusionOptions fusion;
  int threads = 0;  ///< 0: all cores.
  /// Append the attempt to the session's log (plumb-session.log), as the headset app does.
  bool recordToLog = false;
  /// A walk fed frame by frame as a headset feeds it (WalkTracker keeping the recent frames,
  /// the frame rate learnt as it comes) instead of windows read again from the recording.
  bool walkAsWalked = false;
  /// Keep the recording in the outcome (for a timeline); by default it is dropped once fused,
  /// as the headset does.
  bool keepRecording = false;
  /// Keep the registered workspace's base level (for live alignment feedback).
  bool keepRegisteredWorkspace = false;
  /// Keep this workspace's instead (manual alignment in a room the user picked). A pack
  /// without it is refused: Error(InvalidArgument) naming the pack.
  std::optional<int> keepWorkspace;
  /// When the pack has markers and the session a PV stream: find the markers in it and
  /// combine them with the geometry (summary "method": geometry, markers or hybrid).
  bool useMarkers = true;
};

/// How a session's pose was found: by the engine's geometry, by QR markers, by both, or set by
/// hand (manual alignment). Studio's summary line and the reports tell the user which.
enum class AlignmentMethod { Geometry, Markers, Hybrid, ByHand };
/// "geometry", "markers", "hybrid", "manual": the words of the summaries and the session log.
const char* alignmentMethodName(AlignmentMethod method);

/// The workspace of `pack` that `text` names: an index (0-based, as `plumb simulate --room`
/// takes) or a workspace name. Error(InvalidArgument) naming `packPath` and listing the names
/// otherwise.
int workspaceNamed(const Pack& pack, const QString& text, const std::string& packPath);

/// The simulator's true pose of a session (its truth.json), when the folder has one.
std::optional<Eigen::Matrix4d> sessionTruthPose(const QString& folder);

/// The request's registration options with its workspace and near room (names or indices of
/// `pack`) joined to the prior; Error(InvalidArgument) naming the pack for a name it lacks.
RegistrationOptions requestOptions(const RegisterRequest& request, const Pack& pack);

/// Limits the engine's threads while the returned object lives (0: all cores).
std::shared_ptr<void> limitThreads(int threads);

/// Right, as the benchmarks count it: within 5 cm and 1 degree at the headset.
bool rightPose(const PoseError& e);

struct SessionRegistration {
  FusedScan fused;
  PreparedScan scan;
  RegistrationResult result;
  double fuseSeconds = 0;
  WorkTally fuseWork;  ///< What fusing the frames did (WorkCount.h).
};

/// Prepares the fused scan with the pack's parameters and registers it.
SessionRegistration registerFusedScan(const RegistrationModel& model, FusedScan fused,
                                      double fuseSeconds, const RegistrationOptions& options,
                                      const Progress& progress);

struct RegisterOutcome {
  SessionRegistration registration;
  std::optional<PoseError> errorToTruth;  ///< When the session folder holds a truth.json.
  QJsonObject summary;                    ///< What `plumb register --json` prints.
  /// What the recording reader tolerated (a cut archive, frames without a pose, ...).
  std::vector<std::string> recordingWarnings;
  /// "depth" (a Long Throw recording) or "mesh" (the headset's mesh of the room, MeshCapture.h).
  QString captureKind = QStringLiteral("depth");
  /// The recording itself, when RegisterRequest::keepRecording.
  std::shared_ptr<const Recording> recording;
  /// The workspace kept (RegisterRequest::keepWorkspace, else the registered one with
  /// keepRegisteredWorkspace): its index (-1: none kept), name, probes and base level, in the
  /// pack frame.
  int keptWorkspace = -1;
  std::string keptWorkspaceName;
  std::vector<Vec3f> keptWorkspaceProbes;
  std::shared_ptr<const PackLevel> keptBase;
  Vec3d packOrigin = Vec3d::Zero();
  PackParameters packParameters;
  RegistrationOptions options;  ///< The options the registration ran with.
  QJsonObject markers;          ///< The session's markers (MarkerReplay), when looked for.
  /// How the pose was found; the summary's "method" says the same in words.
  AlignmentMethod method = AlignmentMethod::Geometry;
};

RegisterOutcome runRegister(const RegisterRequest& request, const Progress& progress);

/// A pose (T_bim_from_world) as the JSON summaries write it: 16 numbers, row-major.
QJsonArray rowMajor(const Eigen::Matrix4d& m);

/// The work counted (WorkCount.h) as the JSON summaries write it: each kind done, by name.
QJsonObject workJson(const WorkTally& work);

/// Appends a registration record to the session's log (plumb-session.log): method, status,
/// room and T_bim_from_world, and for the engine's own ("geometry") its fitness, RMSE, margin
/// and reason.
void recordRegistration(const QString& sessionFolder, const RegistrationResult& result,
                        AlignmentMethod method);

/// When the folder has the simulator's truth.json: the outcome's error to it, in the outcome
/// and its summary.
void compareWithTruth(const QString& sessionFolder, RegisterOutcome& outcome);

/// The JSON of a result (status, workspace, T_bim_from_world as 16 numbers row-major, ...).
QJsonObject registrationJson(const SessionRegistration& registration, const Pack& pack);

}  // namespace plumb
