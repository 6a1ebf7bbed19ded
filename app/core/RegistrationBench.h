#pragma once
// `plumb bench registration`: random trials (room, heading, noise seed) simulated in a pack's
// rooms and registered, with success, false-confident rate, errors and times per method.

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <vector>

#include <random>

#include "desktop/sim/CaptureVariety.h"
#include "desktop/sim/SensorSimulator.h"
#include "headset/capture/ScanFusion.h"
#include "headset/registration/Registration.h"

namespace plumb {

struct RegistrationBenchRequest {
  QString packPath;
  QString modelPath;
  int trials = 20;
  std::uint64_t seed = 1;
  /// The captures, taken in turn trial by trial (several: a mix).
  std::vector<CaptureKind> captures{CaptureKind::Standard};
  /// Sites that differ from the model (drawAsBuilt: a wall off, an element missing, clutter).
  bool asBuilt = false;
  RegistrationOptions options;
  QStringList peers;   ///< "open3d" (RANSAC + ICP) and/or "fgr" (Open3D's FGR + ICP).
  int peerTrials = 3;  ///< The first trials are also given to the peers (they are slow).
  QString peerScript;  ///< tests/bench/peers/open3d_registration.py
  QString pclPeer;     ///< The bench_pcl_peer executable.
  QString workFolder;  ///< Where the peers' inputs are written.
  /// The first trials' recordings are also registered by `plumb register` in a process of its
  /// own (this executable), whose peak memory is the engine's.
  int memoryTrials = 3;
  /// Ablation: the "plumb" method is replaced by one RANSAC over the whole building's merged
  /// fine cloud (WholeBuildingRegistration), reported as "whole-building".
  bool wholeBuilding = false;
  QString plumbExecutable;
  /// Each trial also registered near an expected pose with this prior's radius and heading:
  /// method "expected" with the truth moved within the radius (uniform over its disc),
  /// "expected-off" with it moved 2 to 4 radii, where the prior is wrong and must be refused.
  bool expectedPoseTrials = false;
  /// Each trial's sweep also registered as the headset's own mesh of the room (method "mesh",
  /// DeviceMesh.h): the same trials captured as a device's spatial mapping.
  bool meshCaptures = false;
  PosePrior expectedPose;
};

struct TrialOutcome {
  CaptureKind capture = CaptureKind::Standard;
  bool asBuilt = false;
  int room = -1;
  int foundRoom = -1;
  std::string status;
  double translationErrorM = 0;
  double rotationErrorDeg = 0;
  double milliseconds = 0;  ///< Scan features + registration (the fused scan is the input).
  /// Plumb's stages: "features" (the scan's), then the registration's own.
  std::vector<RegistrationStage> stages;
  double peakRssMb = 0;      ///< A peer's process (0 for Plumb's in-process trials).
  int truthRank = -1;        ///< Rank of the true room among the candidates (0 = first).
  int truthCoarseRank = -1;  ///< Its rank in the coarse stage (the top ones go on).
  double score = 0, margin = 0;
  RunnerUpKind runnerUpKind = RunnerUpKind::None;
  int runnerUpRoom = -1;
  double fitness = 0, coverage = 0;
  double bestOnly = 0, runnerUpOnly = 0;  ///< RegistrationResult::bestOnlyShare and the reverse.
  double planStructure = 0;               ///< PlanStructure::weakestShare of the scan.
  double firmness = 0;                    ///< RegistrationResult::firmness.
  double peerTransform[16] = {};  ///< A peer's answer (pack frame <- scan frame), row-major.
  bool success = false;           ///< Registered, < 5 cm and < 1 degree at the headset.
  bool falseConfident = false;    ///< Registered with a wrong room or pose.
  bool twin = false;              ///< The trial's room has a twin (RegistrationModel::twins).
  bool twinNamedRight = false;    ///< `ambiguous` with twin rooms, the right pose among them.
};

struct MethodSummary {
  std::string name;
  std::vector<TrialOutcome> trials;
  double peakRssMb = 0;  ///< The largest peak of the method's own registration processes.
  QJsonObject json() const;
};

/// Runs the trials for Plumb's method and, on the first `peerTrials`, for each peer with the
/// same inputs (Plumb's fused scan and its features, the pack's clouds and features). Returns
/// the methods, Plumb first; `progress` reports per trial.
std::vector<MethodSummary> runRegistrationTrials(const RegistrationBenchRequest& request,
                                                 const Progress& progress);

/// The rooms trials are drawn from: for each IfcSpace the pack's workspaces lie in, the
/// workspace with most of its probes in it (a space is where people work; a workspace found
/// under a roof or in a shaft is not); every workspace when the model has no spaces.
std::vector<int> trialRooms(const Pack& pack);

/// One random trial's capture: a room of `pack` (from trialRooms) and a seed drawn from `rng`, and
/// a capture of `kind` drawn from that seed (the rooms and seeds do not depend on the kind), with
/// `asBuilt` a site that differs from the model (drawAsBuilt), simulated and fused.
struct RandomSweep {
  int workspace = -1;
  Simulation simulation;
  FusedScan fused;
};
RandomSweep simulateRandomSweep(const Model& model, const Pack& pack, std::mt19937_64& rng,
                                CaptureKind kind = CaptureKind::Standard, bool asBuilt = false);

/// The summary (one row per method) and the trials (one row per method and trial) as CSV.
std::string summaryCsv(const std::vector<MethodSummary>& methods);
std::string trialsCsv(const std::vector<MethodSummary>& methods);

/// Runs `plumb register ARGUMENTS --json --quiet` (`plumb`: the executable) in its own process,
/// as a headset runs the engine alone; its peak memory (MB). Error(ExternalTool) with its
/// stderr when it fails.
double registerProcessPeakMb(const QString& plumb, const QStringList& arguments);

/// The `q` quantile of `values` (linear between neighbours), 0 when empty.
double quantile(std::vector<double> values, double q);

}  // namespace plumb
