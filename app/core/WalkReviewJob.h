#pragma once
// `plumb review --walk` as a function: a walkthrough registered along the way (WalkJob.h), each
// frame fused with its own review pose (PosedFusion.h), and the whole walk's capture compared
// with the model element by element as a sweep's is (ReviewJob.h). Every element in view names
// the rooms it was seen from (the workspace at the sensor positions of its points), and the
// review lists the rooms the walk entered. When the folder holds a simulator's truth with every
// frame's pose, the walk is reviewed again from the true poses, and the verdicts compared.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/ReviewJob.h"
#include "core/WalkJob.h"
#include "headset/registration/WalkRefinement.h"

namespace plumb {

/// Two reviews of the same elements, one from the walk's poses and one from the truth's.
struct WalkVerdicts {
  struct Difference {
    std::size_t element = 0;
    ElementStatus walk = ElementStatus::NotObserved, truth = ElementStatus::NotObserved;
  };
  int elements = 0;  ///< In view in the truth's review: the elements the walk saw.
  int same = 0;      ///< Of those, with the walk's verdict the same as the truth's.
  std::vector<Difference> differing;
  double share() const { return elements > 0 ? double(same) / elements : 0.0; }
};

/// Compares the walk's verdicts with the truth's, element by element.
WalkVerdicts compareVerdicts(const std::vector<ElementReview>& walk,
                             const std::vector<ElementReview>& truth);

struct WalkReviewOptions {
  WalkTrackingOptions tracking;
  /// Refine the review poses before reviewing (WalkRefinement.h); false reviews each frame in
  /// the walk registration's review pose.
  bool refine = true;
  WalkRefinementOptions refinement;
};

/// A registered walk's review, from its poses refined (or its own review poses), and with a truth
/// against a review from the true poses.
struct WalkPoseReview {
  ReviewOutcome review;
  std::optional<RefinedWalk> refined;
  std::size_t framesPlaced = 0, framesWithoutPose = 0;
  std::optional<WalkVerdicts> verdicts;  ///< With a truth.
  /// With a truth: per frame reviewed, how far its pose (and the walk registration's review
  /// pose) puts the headset from the truth.
  std::vector<double> poseTErrM, unrefinedTErrM;
};

/// A walk reviewed from the simulator's true poses: what the walk's own review is judged by.
struct WalkTruthReview {
  WalkTruthPoses poses;
  ReviewOutcome review;
};

/// The review of every frame of `reader` in its true pose, against `model` (moved in and back
/// out).
WalkTruthReview reviewFromTruth(Model& model, const RecordingReader& reader, WalkTruthPoses truth,
                                const ReviewRequest& request, const Progress& progress);

/// Reviews `walk` (registered from `reader`) against `model` (moved in and back out), refining
/// its poses with `pack`'s shells first unless `options.refine` is false; with `truth`, judges
/// it against the truth's review. A walk with no pose anywhere has an empty review: against a
/// truth, every element the truth's review has in view differs.
WalkPoseReview reviewWalkPoses(Model& model, const RecordingReader& reader, const PackFile& pack,
                               const WalkRegistration& walk, const WalkTruthReview* truth,
                               const ReviewRequest& request, const WalkReviewOptions& options,
                               const Progress& progress);

struct WalkReviewOutcome : WalkPoseReview {
  RegisterWalkOutcome walk;  ///< review's elementRooms and roomNames filled from it.
};

/// `request.registration` names the pack and the walk's folder; its manual pose and room are not
/// a walk's. Throws Error(InvalidArgument) naming the folder when no frame of the walk got a
/// pose (the walk never registered).
WalkReviewOutcome runReviewWalk(const ReviewRequest& request, const WalkReviewOptions& options,
                                const Progress& progress);

}  // namespace plumb
