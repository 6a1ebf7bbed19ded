#include "headset/session/RegistrationRecords.h"

namespace plumb {
namespace {

nlohmann::json rowMajorPose(const Eigen::Matrix4d& m) {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < 16; ++k) out.push_back(m(k / 4, k % 4));
  return out;
}

}  // namespace

nlohmann::json registrationRecord(const RegistrationResult& r, const std::string& method) {
  nlohmann::json record = {{"type", "registration"},
                           {"method", method},
                           {"status", registrationStatusName(r.status)},
                           {"workspace", r.workspace},
                           {"workspaceName", r.workspaceName}};
  if (method == "geometry") {
    record["fitness"] = r.fitness;
    record["inlierRmse"] = r.inlierRmse;
    record["margin"] = r.margin;
    record["reason"] = r.reason;
  }
  record["T_bim_from_world"] = rowMajorPose(r.T_bim_from_world);
  return record;
}

nlohmann::json walkAttemptRecord(const WalkAttempt& a) {
  nlohmann::json record = {{"type", "walk registration"},
                           {"method", "geometry"},
                           {"frame", a.frame},
                           {"timestamp", std::to_string(a.timestamp)},
                           {"why", a.why},
                           {"kidnapped", a.kidnapped},
                           {"accepted", a.accepted},
                           {"status", registrationStatusName(a.status)},
                           {"reason", a.reason},
                           {"workspace", a.workspace},
                           {"workspaceName", a.workspaceName},
                           {"fitness", a.fitness},
                           {"score", a.score},
                           {"walkedM", a.walkedM},
                           {"movedM", a.movedM}};
  record["T_bim_from_world"] = rowMajorPose(a.T_bim_from_world);
  return record;
}

}  // namespace plumb
