#include "core/IcpAblation.h"

#include <algorithm>
#include <random>

#include "core/RegisterJob.h"
#include "core/RegistrationBench.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/sim/SensorSimulator.h"
#include "headset/capture/ScanFusion.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/Icp.h"
#include "headset/registration/Registration.h"

namespace plumb {
namespace {

struct Start {
  const char* name;
  float translationM;
  float rotationDeg;
};

struct Schedule {
  const char* name;
  std::vector<float> factors;  ///< x base voxel
};

}  // namespace

QJsonObject runIcpAblation(const IcpAblationRequest& request, const Progress& progress) {
  const Model model = importModel(request.modelPath.toStdString());
  const Pack pack = readPackFile(request.packPath.toStdString());
  const float base = float(pack.parameters.baseM);
  const Start starts[] = {{"low", 0.05f, 1.0f}, {"medium", 0.15f, 4.0f}, {"high", 0.30f, 8.0f}};
  const Schedule schedules[] = {{"multi-scale", {3.0f, 3.0f, 1.2f, 0.5f}},
                                {"coarse", {3.0f, 3.0f, 3.0f, 3.0f}},
                                {"medium", {1.2f, 1.2f, 1.2f, 1.2f}},
                                {"fine", {0.5f, 0.5f, 0.5f, 0.5f}}};
  std::mt19937_64 rng(request.seed);
  // errors[start][schedule] -> (t, r, rmse) per trial
  std::vector<std::vector<std::vector<std::array<double, 3>>>> errors(
      3, std::vector<std::vector<std::array<double, 3>>>(4));
  const Eigen::Matrix4d toPack = [&] {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topRightCorner<3, 1>() = -pack.origin;
    return m;
  }();
  const RegistrationOptions defaults;
  for (int k = 0; k < request.trials; ++k) {
    progress.update("ICP ablation", double(k) / request.trials);
    const RandomSweep sweep = simulateRandomSweep(model, pack, rng);
    const Simulation& simulated = sweep.simulation;
    const FusedScan& fused = sweep.fused;
    const PreparedScan scan = prepareScan(fused, pack.parameters, defaults);
    const PackLevel& target =
        pack.workspaces[std::size_t(sweep.workspace)].level(PackLevelId::Base);
    // True pose from the scan frame to the pack frame.
    const Eigen::Matrix4f truth =
        (toPack * simulated.truth.T_bim_from_world * scan.scanFromWorld.inverse()).cast<float>();
    for (int s = 0; s < 3; ++s) {
      std::uniform_real_distribution<float> angle(0, 2 * 3.14159265f);
      const float a = angle(rng);
      Eigen::Matrix4f offset = Eigen::Matrix4f::Identity();
      offset.topLeftCorner<3, 3>() =
          Eigen::AngleAxisf(starts[s].rotationDeg * 3.14159265f / 180, Vec3f::UnitZ())
              .toRotationMatrix();
      // Turned about the headset's start position (not the pack origin), then shifted.
      const Vec3f centre = truth.topRightCorner<3, 1>();
      offset.topRightCorner<3, 1>() =
          centre - offset.topLeftCorner<3, 3>() * centre +
          starts[s].translationM * Vec3f(std::cos(a), std::sin(a), 0.0f);
      const Eigen::Matrix4f initial = offset * truth;
      for (int c = 0; c < 4; ++c) {
        IcpOptions options;
        for (float f : schedules[c].factors) options.phases.push_back({f * base, 30});
        const IcpResult r =
            icpPointToPlane(scan.base.points, target.points, target.normals, initial, options);
        const PoseError e = poseError(r.transform.cast<double>(), truth.cast<double>(),
                                      Vec3d::Zero());  // the scan frame's origin is the headset
        errors[std::size_t(s)][std::size_t(c)].push_back(
            {e.translationM, e.rotationDeg, r.inlierRmse});
      }
    }
  }
  QJsonObject out;
  for (int s = 0; s < 3; ++s) {
    QJsonObject perStart;
    for (int c = 0; c < 4; ++c) {
      std::vector<double> t, r, rmse;
      int converged = 0;
      for (const auto& e : errors[std::size_t(s)][std::size_t(c)]) {
        t.push_back(e[0]);
        r.push_back(e[1]);
        rmse.push_back(e[2]);
        converged += e[0] < 0.02 && e[1] < 0.5 ? 1 : 0;
      }
      perStart.insert(
          QString::fromLatin1(schedules[c].name),
          QJsonObject{{"median_t_err_m", quantile(t, 0.5)},
                      {"median_r_err_deg", quantile(r, 0.5)},
                      {"median_rmse_m", quantile(rmse, 0.5)},
                      {"converged_rate", double(converged) / std::max(1, request.trials)}});
    }
    out.insert(QString::fromLatin1(starts[s].name), perStart);
  }
  return out;
}

}  // namespace plumb
