#pragma once
// `plumb simulate` as a function: a simulated Long Throw sweep in one room of a pack, or a walk
// through many of them, written as a StreamRecorder recording with its truth.json.

#include <QJsonObject>
#include <QString>

#include <optional>

#include "desktop/sim/SensorSimulator.h"
#include "desktop/sim/WalkSimulator.h"

namespace plumb {

struct SimulateRequest {
  QString modelPath;
  QString packPath;
  QString deviationsPath;  ///< Empty: the as-built equals the BIM.
  /// A site that differs from the model, drawn with the seed for the room (drawAsBuilt, as the
  /// registration bench's mixed sites): instead of `deviationsPath`; needs a workspace.
  bool randomAsBuilt = false;
  QString lutPath;  ///< Empty: the synthetic ray table.
  QString outputFolder;
  SimulationOptions options;
  /// The pack's markers are printed on the as-built walls: the PV camera sees them (a PV
  /// stream is written when one is in view). False: no PV stream.
  bool renderMarkers = true;
  /// The sweep written as the headset's own mesh of the room (DeviceMesh.h: mesh.ply and
  /// mesh_path.txt) instead of its depth frames and PV stream.
  bool asMesh = false;
  /// A walk through the building's rooms instead of a sweep in one (`options` then gives only
  /// the noise and the ray table; the walk's own seed is walkOptions.seed).
  bool walk = false;
  WalkOptions walkOptions;
};

struct SimulateOutcome {
  Simulation simulation;          ///< A sweep's (its recording's frames included).
  std::optional<WalkTruth> walk;  ///< A walk's truth (its frames went to the folder).
  std::size_t frames = 0;
  QString truthPath;
  QJsonObject summary;
};

SimulateOutcome runSimulate(const SimulateRequest& request, const Progress& progress);

/// The walk `options` describes simulated into `folder` frame by frame (RecordingWriter), and
/// its truth.json. On an error the recording is left unwritten, and a folder this made is
/// removed again when empty.
WalkTruth writeSimulatedWalk(const Model& model, const Pack& pack, const WalkOptions& options,
                             const QString& folder, const Progress& progress);

/// Reads a "Depth Long Throw_lut.bin" for the simulator (the engine's reader, plus the check
/// that every ray is a unit vector); throws Error naming the file.
std::vector<Vec3f> readRayTable(const QString& path);

}  // namespace plumb
