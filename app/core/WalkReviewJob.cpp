#include "core/WalkReviewJob.h"

#include <QJsonArray>
#include <algorithm>

#include "core/RegistrationBench.h"
#include "desktop/import/ModelImporter.h"
#include "headset/capture/PosedFusion.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

/// A room counts as one an element was seen from when this many of its points were.
constexpr std::size_t kMinPointsFromRoom = 10;

/// Per element, the workspaces the sensor stood in when it saw at least kMinPointsFromRoom of
/// the element's points, in the order the fused points first show them.
std::vector<std::vector<int>> roomsSeenFrom(const ReviewOutcome& review,
                                            const RegisterWalkOutcome& walk) {
  std::vector<std::vector<int>> rooms(review.elements.size());
  std::vector<std::vector<std::size_t>> counts(review.elements.size());
  const Vec3d meshToPack = review.model.origin - walk.packOrigin;
  for (std::size_t i = 0; i < review.deviations.size() && i < review.viewpoints.size(); ++i) {
    const std::uint32_t e = review.deviations[i].element;
    if (e == kNoElement || e >= rooms.size()) continue;
    const int w = walk.rooms->at((review.viewpoints[i].cast<double>() + meshToPack).cast<float>());
    if (w < 0) continue;
    std::vector<std::size_t>& count = counts[e];
    if (count.size() <= std::size_t(w)) count.resize(std::size_t(w) + 1, 0);
    if (++count[std::size_t(w)] == kMinPointsFromRoom) rooms[e].push_back(w);
  }
  return rooms;
}

/// The walk's frames placed by `pose`, reviewed against `model` (moved in and back out).
ReviewOutcome reviewWalkFrames(Model& model, const RecordingReader& reader, const FramePose& pose,
                               const ReviewRequest& request, PosedScan& placed,
                               const Progress& progress) {
  placed = fusePosed(reader, pose, request.registration.fusion, progress);
  ReviewOutcome out;
  out.model = std::move(model);
  if (placed.framesPlaced > 0)
    reviewPlacedCapture(out, placed.fused, placed.T_bim_from_world, request.review, progress);
  model = std::move(out.model);
  return out;
}

QJsonObject verdictsJson(const WalkVerdicts& v, const Model& model) {
  QJsonArray differing;
  for (const WalkVerdicts::Difference& d : v.differing)
    differing.append(
        QJsonObject{{"globalId", QString::fromStdString(model.elements[d.element].globalId)},
                    {"type", QString::fromStdString(model.elements[d.element].type)},
                    {"walk", QLatin1String(elementStatusName(d.walk))},
                    {"truth", QLatin1String(elementStatusName(d.truth))}});
  return {
      {"elements", v.elements}, {"same", v.same}, {"share", v.share()}, {"differing", differing}};
}

QJsonArray roomsVisitedJson(const WalkRegistration& walk) {
  QJsonArray rooms;
  for (const WalkRoomVisit& r : walk.rooms) rooms.append(QString::fromStdString(r.name));
  return rooms;
}

}  // namespace

WalkVerdicts compareVerdicts(const std::vector<ElementReview>& walk,
                             const std::vector<ElementReview>& truth) {
  WalkVerdicts out;
  for (std::size_t e = 0; e < truth.size(); ++e) {
    if (!inView(truth[e])) continue;
    ++out.elements;
    const ElementStatus mine = e < walk.size() ? walk[e].status : ElementStatus::NotObserved;
    if (mine == truth[e].status)
      ++out.same;
    else
      out.differing.push_back({e, mine, truth[e].status});
  }
  return out;
}

WalkTruthReview reviewFromTruth(Model& model, const RecordingReader& reader, WalkTruthPoses truth,
                                const ReviewRequest& request, const Progress& progress) {
  WalkTruthReview out{std::move(truth), {}};
  const FramePose truePose = [&](std::size_t f) -> std::optional<Eigen::Matrix4d> {
    const Eigen::Matrix4d* p = out.poses.at(reader.timestamp(f));
    if (!p) return std::nullopt;
    return *p;
  };
  PosedScan placed;
  out.review = reviewWalkFrames(model, reader, truePose, request, placed, progress);
  return out;
}

WalkPoseReview reviewWalkPoses(Model& model, const RecordingReader& reader, const PackFile& pack,
                               const WalkRegistration& walk, const WalkTruthReview* truth,
                               const ReviewRequest& request, const WalkReviewOptions& options,
                               const Progress& progress) {
  WalkPoseReview out;
  if (options.refine)
    out.refined =
        refineWalk(reader, pack, walk, request.registration.fusion, options.refinement, progress);
  // The walk registration's review poses, once (each is a trend fitted at its frame).
  std::vector<std::optional<Eigen::Matrix4d>> own(walk.odometry.timestamps.size());
  for (std::size_t f = 0; f < own.size(); ++f) own[f] = walk.review(f);
  const FramePose framePose = [&](std::size_t f) -> std::optional<Eigen::Matrix4d> {
    if (out.refined) return out.refined->at(f);
    if (f < own.size()) return own[f];
    return std::nullopt;
  };
  PosedScan placed;
  out.review = reviewWalkFrames(model, reader, framePose, request, placed, progress);
  out.framesPlaced = placed.framesPlaced;
  out.framesWithoutPose = placed.framesWithoutPose;
  if (!truth) return out;
  out.verdicts = compareVerdicts(out.review.elements, truth->review.elements);
  for (std::size_t f = 0; f < own.size(); ++f) {
    const std::optional<Eigen::Matrix4d> mine = framePose(f);
    const Eigen::Matrix4d* right = truth->poses.at(walk.odometry.timestamps[f]);
    if (!mine || !right) continue;
    out.poseTErrM.push_back(poseError(*mine, *right, walk.odometry.heads[f]).translationM);
    if (own[f])
      out.unrefinedTErrM.push_back(poseError(*own[f], *right, walk.odometry.heads[f]).translationM);
  }
  return out;
}

WalkReviewOutcome runReviewWalk(const ReviewRequest& request, const WalkReviewOptions& options,
                                const Progress& progress) {
  WalkReviewOutcome out;
  progress.update("reading model", 0.0);
  Model model = importModel(request.modelPath.toStdString(), ImportOptions{}, progress);
  out.walk = runRegisterWalk(request.registration, options.tracking, progress);
  const RecordingReader reader(request.registration.sessionFolder.toStdString());
  const WalkRegistration& walk = out.walk.walk;
  PackLoad load;
  load.baseLevel = false;
  load.elements = false;
  load.coarseFeatures = false;
  const PackFile pack(request.registration.packPath.toStdString(), load);
  std::optional<WalkTruthReview> truth;
  if (std::optional<WalkTruthPoses> poses = readWalkTruth(request.registration.sessionFolder))
    truth = reviewFromTruth(model, reader, std::move(*poses), request, progress);
  static_cast<WalkPoseReview&>(out) = reviewWalkPoses(
      model, reader, pack, walk, truth ? &*truth : nullptr, request, options, progress);
  if (out.framesPlaced == 0)
    throw Error(ErrorCode::InvalidArgument, request.registration.sessionFolder.toStdString(),
                "no frame of the walk in " + request.registration.sessionFolder.toStdString() +
                    " registered; deviations need a confident pose (name the room the walk "
                    "starts in: --workspace ROOM, or --near ROOM among twin rooms)");
  QJsonObject againstTruth;
  if (out.verdicts) {
    againstTruth = verdictsJson(*out.verdicts, model);
    againstTruth.insert(QStringLiteral("median_pose_t_err_m"), quantile(out.poseTErrM, 0.5));
    againstTruth.insert(QStringLiteral("p95_pose_t_err_m"), quantile(out.poseTErrM, 0.95));
    againstTruth.insert(QStringLiteral("median_unrefined_t_err_m"),
                        quantile(out.unrefinedTErrM, 0.5));
    againstTruth.insert(QStringLiteral("p95_unrefined_t_err_m"),
                        quantile(out.unrefinedTErrM, 0.95));
  }
  out.review.model = std::move(model);
  out.review.roomNames = out.walk.workspaceNames;
  for (const WalkRoomVisit& r : walk.rooms) out.review.roomsVisited.push_back(r.workspace);
  out.review.elementRooms = roomsSeenFrom(out.review, out.walk);
  out.review.summary = reviewSummaryJson(out.review);
  out.review.summary.insert(QStringLiteral("walk"), out.walk.summary);
  out.review.summary.insert(QStringLiteral("roomsVisited"), roomsVisitedJson(walk));
  out.review.summary.insert(QStringLiteral("framesReviewed"), double(out.framesPlaced));
  out.review.summary.insert(QStringLiteral("framesWithoutPose"), double(out.framesWithoutPose));
  if (out.refined)
    out.review.summary.insert(QStringLiteral("refinement"),
                              QJsonObject{{"windows", double(out.refined->windows)},
                                          {"windowsUsed", double(out.refined->windowsUsed)},
                                          {"medianCorrectionM", out.refined->medianCorrectionM}});
  if (out.verdicts) out.review.summary.insert(QStringLiteral("againstTruth"), againstTruth);
  return out;
}

}  // namespace plumb
