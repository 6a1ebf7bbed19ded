#pragma once
// `plumb register --walk` as a function: a walkthrough recording registered along the way
// (WalkRegistration.h), and, when the folder holds a simulator's truth with every frame's pose,
// how far the walk's poses are from it where each room is entered. The walk benchmark judges
// its walks with the same functions.

#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/RegisterJob.h"
#include "headset/registration/RoomLocator.h"
#include "headset/registration/WalkRegistration.h"

namespace plumb {

/// truth.json's framePoses: each frame's true T_bim_from_world and room, by exact timestamp.
struct WalkTruthPoses {
  std::vector<std::uint64_t> timestamps;
  std::vector<Eigen::Matrix4d> poses;
  std::vector<int> workspaces;
  /// The pose of the frame stamped `timestamp`, or none.
  const Eigen::Matrix4d* at(std::uint64_t timestamp) const;
};

/// The framePoses of `folder`'s truth.json, read with their timestamps exact; none when the
/// folder has no truth or its truth has no framePoses (a sweep's). Throws Error(Corrupt) naming
/// the file when the framePoses are malformed.
std::optional<WalkTruthPoses> readWalkTruth(const QString& folder);

/// How a walk's poses compare with the truth.
struct WalkAccuracy {
  std::vector<double> roomTErrM, roomRErrDeg;  ///< At each room entered (the truth's rooms).
  int roomsEntered = 0;
  int roomsWithoutPose = 0;         ///< Entered where the method had no pose (after a break).
  std::vector<double> reviewTErrM;  ///< Every frame's review pose (plumb only).
  int registrations = 0;
  int wrongRegistrations = 0;      ///< Accepted, and off by more than 5 cm or 1 degree.
  std::vector<double> registerMs;  ///< Near a prior (plumb) or kidnapped (single).
  /// Each attempt's pose against the truth at its frame, accepted or not (-1: no truth there).
  std::vector<PoseError> attemptErrors;
  /// The walk's review (plumb, with the walk benchmark's --review): elements in view in the
  /// review from the truth, those with the walk's verdict the same (reviewed in the refined
  /// poses, and in the unrefined), and every frame's refined pose against the truth.
  int reviewElements = 0, reviewSame = 0;
  std::vector<double> refinedTErrM;
  int unrefinedReviewSame = 0;  ///< The same from the walk registration's own review poses.
};

/// `single`: judge the walk's first registration as a baseline held by tracking alone.
WalkAccuracy walkAccuracy(const WalkRegistration& walk, const WalkTruthPoses& truth, bool single);

struct RegisterWalkOutcome {
  WalkRegistration walk;
  std::optional<WalkAccuracy> accuracy;
  QJsonObject summary;
  /// The pack's rooms, for naming where the walk's points were seen from.
  std::shared_ptr<const RoomLocator> rooms;
  std::vector<std::string> workspaceNames;
  Vec3d packOrigin = Vec3d::Zero();
};

RegisterWalkOutcome runRegisterWalk(const RegisterRequest& request, const WalkTrackingOptions& walk,
                                    const Progress& progress);

}  // namespace plumb
