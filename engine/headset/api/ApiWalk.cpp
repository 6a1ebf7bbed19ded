// The C API's walks (plumb/plumb.h): a recording through many rooms registered frame by frame
// as it is walked (WalkTracker), the live pose after each frame, the review pose after it ends.
#include "headset/api/ApiObjects.h"
#include "headset/common/Error.h"

namespace {

using plumb::api::guarded;
using plumb::api::require;
using plumb::api::requireIndex;
using plumb::api::rowMajorFromMatrix;

PlumbWalkObject& walkOf(PlumbWalk walk) {
  require(walk, "the walk");
  return *walk;
}

const plumb::WalkRegistration& finishedOf(const PlumbWalkObject& walk) {
  if (!walk.finished)
    throw plumb::Error(plumb::ErrorCode::InvalidArgument, "",
                       "the walk has not finished (plumbWalkFinish)");
  return *walk.finished;
}

}  // namespace

extern "C" {

PlumbError plumbWalkNew(PlumbPack pack, const PlumbDepthCamera* camera, const PlumbPrior* start,
                        PlumbWalk* walk) {
  return guarded([&] {
    require(pack, "the pack");
    require(camera, "the depth camera");
    require(walk, "the walk to make");
    *walk = nullptr;
    PlumbPrior where;
    plumbPriorInit(&where);
    if (start != nullptr) {
      where.workspace = start->workspace;
      where.near_workspace = start->near_workspace;
    }
    const plumb::RegistrationOptions options = plumb::api::registrationOptions(*pack, &where);
    std::vector<Eigen::Vector3f> lut;
    Eigen::Matrix4d rig2cam;
    plumb::api::takeCamera(*camera, lut, rig2cam);
    auto object = std::make_unique<PlumbWalkObject>();
    object->pack = pack;
    object->tracker =
        std::make_unique<plumb::WalkTracker>(*pack->model, options, plumb::WalkTrackingOptions{},
                                             plumb::FusionOptions{}, std::move(lut), rig2cam);
    *walk = object.release();
  });
}

void plumbWalkRelease(PlumbWalk walk) {
  delete walk;
}

PlumbError plumbWalkAddDepthFrame(PlumbWalk walk, const PlumbDepthFrame* frame,
                                  PlumbWalkUpdate* update) {
  return guarded([&] {
    PlumbWalkObject& w = walkOf(walk);
    require(frame, "the frame");
    if (w.finished)
      throw plumb::Error(plumb::ErrorCode::InvalidArgument, "", "the walk has finished");
    const bool registered = w.tracker->addFrame(plumb::api::depthFrameOf(*frame));
    if (update == nullptr) return;
    *update = PlumbWalkUpdate{};
    update->registered = registered ? 1 : 0;
    const std::optional<Eigen::Matrix4d> live = w.tracker->livePose();
    update->has_pose = live ? 1 : 0;
    rowMajorFromMatrix(live ? *live : Eigen::Matrix4d::Identity(), update->bim_from_world);
    update->attempt_count = w.tracker->attempts().size();
  });
}

PlumbError plumbWalkGetAttempt(PlumbWalk walk, size_t index, PlumbWalkAttempt* attempt) {
  return guarded([&] {
    const PlumbWalkObject& w = walkOf(walk);
    require(attempt, "the attempt");
    const auto& attempts = w.attempts();
    requireIndex(index, attempts.size(), "attempt");
    const plumb::WalkAttempt& a = attempts[index];
    *attempt = PlumbWalkAttempt{};
    attempt->frame = a.frame;
    attempt->first_frame = a.firstFrame;
    attempt->timestamp = a.timestamp;
    attempt->kidnapped = a.kidnapped ? 1 : 0;
    attempt->accepted = a.accepted ? 1 : 0;
    attempt->status = std::int32_t(a.status);
    attempt->workspace = a.workspace;
    rowMajorFromMatrix(a.T_bim_from_world, attempt->bim_from_world);
    attempt->score = a.score;
    attempt->moved_m = a.movedM;
    attempt->turned_deg = a.turnedDeg;
    attempt->walked_m = a.walkedM;
    attempt->seconds = a.seconds;
    attempt->why = a.why.c_str();
    attempt->reason = a.reason.c_str();
  });
}

PlumbError plumbWalkFinish(PlumbWalk walk, PlumbWalkSummary* summary) {
  return guarded([&] {
    PlumbWalkObject& w = walkOf(walk);
    if (!w.finished) {
      w.finished = w.tracker->finish();
      w.tracker.reset();
    }
    if (summary == nullptr) return;
    const plumb::WalkRegistration& r = *w.finished;
    *summary = PlumbWalkSummary{};
    summary->frames = r.odometry.timestamps.size();
    summary->attempts = r.attempts.size();
    summary->accepted = r.accepted();
    summary->segments = r.segments.size();
    summary->rooms = r.rooms.size();
    summary->breaks = r.odometry.breaks.size();
    summary->seconds = r.seconds;
  });
}

PlumbError plumbWalkGetReviewPose(PlumbWalk walk, size_t frame, int32_t* hasPose,
                                  double bimFromWorld[16]) {
  return guarded([&] {
    const plumb::WalkRegistration& r = finishedOf(walkOf(walk));
    require(hasPose, "has_pose");
    require(bimFromWorld, "the pose");
    requireIndex(frame, r.odometry.timestamps.size(), "frame");
    const std::optional<Eigen::Matrix4d> pose = r.review(frame);
    *hasPose = pose ? 1 : 0;
    rowMajorFromMatrix(pose ? *pose : Eigen::Matrix4d::Identity(), bimFromWorld);
  });
}

PlumbError plumbWalkGetRoom(PlumbWalk walk, size_t index, PlumbRoomVisit* room) {
  return guarded([&] {
    const plumb::WalkRegistration& r = finishedOf(walkOf(walk));
    require(room, "the room");
    requireIndex(index, r.rooms.size(), "room");
    const plumb::WalkRoomVisit& v = r.rooms[index];
    *room = PlumbRoomVisit{v.workspace, v.frame, v.timestamp};
  });
}

}  // extern "C"
