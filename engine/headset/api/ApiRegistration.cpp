// The C API's registration (plumb/plumb.h): a capture registered against a pack, kidnapped or
// near what is known, and its result read field by field.
#include <atomic>

#include "headset/api/ApiObjects.h"
#include "headset/common/Error.h"
#include "headset/registration/ScanPreparation.h"

namespace {

using plumb::api::guarded;
using plumb::api::require;
using plumb::api::requireIndex;
using plumb::api::rowMajorFromMatrix;

const PlumbResultObject& resultOf(PlumbResult result) {
  require(result, "the result");
  return *result;
}

void requireWorkspace(std::int32_t workspace, const plumb::Pack& pack, const char* what) {
  if (workspace < -1 || workspace >= std::int32_t(pack.workspaces.size()))
    throw plumb::Error(plumb::ErrorCode::InvalidArgument, "",
                       std::string(what) + " " + std::to_string(workspace) +
                           " is not -1 or a workspace of a pack of " +
                           std::to_string(pack.workspaces.size()));
}

}  // namespace

namespace plumb::api {

/// The pack's registration options with what `prior` knows.
RegistrationOptions registrationOptions(const PlumbPackObject& pack, const PlumbPrior* prior) {
  plumb::RegistrationOptions options = pack.options;
  if (prior == nullptr) return options;
  requireWorkspace(prior->workspace, pack.pack(), "the prior's workspace");
  requireWorkspace(prior->near_workspace, pack.pack(), "the prior's near_workspace");
  if (prior->workspace >= 0) options.prior.workspaces.push_back(prior->workspace);
  options.prior.near = prior->near_workspace;
  if (prior->has_pose != 0) {
    if (!(prior->radius_m > 0) || !(prior->heading_deg >= 0))
      throw plumb::Error(plumb::ErrorCode::InvalidArgument, "",
                         "the prior's radius_m must be above 0 and heading_deg not below");
    plumb::PosePrior pose;
    pose.T_bim_from_world = plumb::api::matrixFromRowMajor(prior->bim_from_world);
    pose.radiusM = prior->radius_m;
    pose.headingDeg = prior->heading_deg;
    options.prior.pose = pose;
  }
  return options;
}

}  // namespace plumb::api

extern "C" {

void plumbPriorInit(PlumbPrior* prior) {
  if (prior == nullptr) return;
  *prior = PlumbPrior{};
  prior->workspace = -1;
  prior->near_workspace = -1;
  prior->has_pose = 0;
  rowMajorFromMatrix(Eigen::Matrix4d::Identity(), prior->bim_from_world);
  const plumb::PosePrior defaults;
  prior->radius_m = defaults.radiusM;
  prior->heading_deg = defaults.headingDeg;
}

PlumbError plumbRegister(PlumbPack pack, PlumbCapture capture, const PlumbPrior* prior,
                         PlumbProgressFunction progress, void* user, PlumbResult* result) {
  return guarded([&] {
    require(pack, "the pack");
    require(capture, "the capture");
    require(result, "the result to make");
    *result = nullptr;
    const plumb::RegistrationOptions options = plumb::api::registrationOptions(*pack, prior);
    std::atomic<bool> cancel{false};
    plumb::Progress told;
    told.cancel = &cancel;
    if (progress != nullptr)
      told.report = [&](const std::string& stage, double fraction) {
        if (progress(user, stage.c_str(), fraction) != 0) cancel = true;
      };
    told.update("describing the scan", 0.0);
    const plumb::PreparedScan scan =
        plumb::prepareScan(capture->fusion.result(), pack->pack().parameters, options);
    told.throwIfCancelled();
    auto object = std::make_unique<PlumbResultObject>();
    object->result = pack->model->registerScan(scan, options, told);
    object->stages.push_back({"fuse", capture->fuseSeconds, capture->fuseWork});
    object->stages.push_back({"features", scan.seconds, scan.work});
    for (const plumb::RegistrationStage& stage : object->result.stages)
      object->stages.push_back(stage);
    object->result.totalSeconds += scan.seconds;
    *result = object.release();
  });
}

void plumbResultRelease(PlumbResult result) {
  delete result;
}

PlumbError plumbResultGetInfo(PlumbResult result, PlumbResultInfo* info) {
  return guarded([&] {
    const PlumbResultObject& object = resultOf(result);
    require(info, "the info");
    const plumb::RegistrationResult& r = object.result;
    *info = PlumbResultInfo{};
    info->status = std::int32_t(r.status);
    info->workspace = r.workspace;
    rowMajorFromMatrix(r.T_bim_from_world, info->bim_from_world);
    info->fitness = r.fitness;
    info->inlier_rmse_m = r.inlierRmse;
    info->coverage = r.coverage;
    info->firmness = r.firmness;
    info->score = r.score;
    info->margin = r.margin;
    info->searched_near_prior = r.searchedNearPrior ? 1 : 0;
    info->prior_moved_m = r.priorMovedM;
    info->prior_turned_deg = r.priorTurnedDeg;
    info->candidate_count = r.candidates.size();
    info->twin_count = r.twins.size();
    info->stage_count = object.stages.size();
    info->seconds = r.totalSeconds;
  });
}

PlumbError plumbResultGetWorkspaceName(PlumbResult result, const char** name) {
  return guarded([&] {
    require(name, "the name");
    *name = resultOf(result).result.workspaceName.c_str();
  });
}

PlumbError plumbResultGetReason(PlumbResult result, const char** reason) {
  return guarded([&] {
    require(reason, "the reason");
    *reason = resultOf(result).result.reason.c_str();
  });
}

PlumbError plumbResultGetGuidance(PlumbResult result, const char** guidance) {
  return guarded([&] {
    require(guidance, "the guidance");
    *guidance = resultOf(result).result.guidance.c_str();
  });
}

PlumbError plumbResultGetCandidate(PlumbResult result, size_t index, PlumbCandidate* candidate) {
  return guarded([&] {
    const auto& candidates = resultOf(result).result.candidates;
    require(candidate, "the candidate");
    requireIndex(index, candidates.size(), "candidate");
    const plumb::RegistrationCandidate& c = candidates[index];
    *candidate =
        PlumbCandidate{c.workspace, c.coarseFitness, c.fineFitness, c.fineCoverage, c.fineScore};
  });
}

PlumbError plumbResultGetTwin(PlumbResult result, size_t index, PlumbTwin* twin) {
  return guarded([&] {
    const auto& twins = resultOf(result).result.twins;
    require(twin, "the twin");
    requireIndex(index, twins.size(), "twin");
    *twin = PlumbTwin{};
    twin->workspace = twins[index].workspace;
    rowMajorFromMatrix(twins[index].T_bim_from_world, twin->bim_from_world);
  });
}

PlumbError plumbResultGetStage(PlumbResult result, size_t index, PlumbStage* stage) {
  return guarded([&] {
    const auto& stages = resultOf(result).stages;
    require(stage, "the stage");
    requireIndex(index, stages.size(), "stage");
    const plumb::RegistrationStage& s = stages[index];
    *stage = PlumbStage{};
    stage->name = s.name.c_str();
    stage->seconds = s.seconds;
    for (std::size_t k = 0; k < plumb::kWorkKinds; ++k) stage->work[k] = s.work.counts[k];
  });
}

}  // extern "C"
