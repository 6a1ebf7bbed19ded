#include "core/RegistrationBench.h"

#include <QJsonArray>
#include <algorithm>
#include <chrono>
#include <random>

#include <sys/resource.h>

#include "core/RegisterJob.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/sim/SensorSimulator.h"
#include "headset/capture/ScanFusion.h"
#include "headset/pack/PackReader.h"

namespace plumb {
namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const std::size_t lo = std::size_t(at);
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (at - double(lo));
}

}  // namespace

double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

QJsonObject MethodSummary::json() const {
  std::vector<double> ms, t, r;
  std::size_t success = 0, falseConfident = 0;
  QJsonArray rows;
  for (const TrialOutcome& o : trials) {
    ms.push_back(o.milliseconds);
    t.push_back(o.translationErrorM);
    r.push_back(o.rotationErrorDeg);
    success += o.success ? 1 : 0;
    falseConfident += o.falseConfident ? 1 : 0;
    rows.append(QJsonObject{{"room", o.room},
                            {"foundRoom", o.foundRoom},
                            {"status", QString::fromStdString(o.status)},
                            {"t_err_m", o.translationErrorM},
                            {"r_err_deg", o.rotationErrorDeg},
                            {"ms", o.milliseconds},
                            {"truthRank", o.truthRank},
                            {"score", o.score},
                            {"margin", o.margin},
                            {"runnerUpKind", QString::fromStdString(o.runnerUpKind)}});
  }
  const double n = std::max<double>(1, double(trials.size()));
  return QJsonObject{{"trials", double(trials.size())},
                     {"success_rate", double(success) / n},
                     {"false_confident_rate", double(falseConfident) / n},
                     {"median_ms", quantile(ms, 0.5)},
                     {"p95_ms", quantile(ms, 0.95)},
                     {"median_t_err_m", quantile(t, 0.5)},
                     {"p95_t_err_m", quantile(t, 0.95)},
                     {"median_r_err_deg", quantile(r, 0.5)},
                     {"p95_r_err_deg", quantile(r, 0.95)},
                     {"peak_rss_mb", peakRssMb()},
                     {"runs", rows}};
}

MethodSummary runRegistrationTrials(const RegistrationBenchRequest& request,
                                    const Progress& progress) {
  const Model model = importModel(request.modelPath.toStdString());
  const Pack pack = readPackFile(request.packPath.toStdString());
  const RegistrationModel engine(pack, request.options);
  std::mt19937_64 rng(request.seed);
  MethodSummary out;
  out.name = "plumb";
  for (int k = 0; k < request.trials; ++k) {
    progress.update("registration trials", double(k) / request.trials);
    SimulationOptions sim;
    sim.workspace =
        int(std::uniform_int_distribution<std::size_t>(0, pack.workspaces.size() - 1)(rng));
    sim.seed = rng();
    const Simulation simulated = simulateSweep(model, pack, sim);
    const FusedScan fused = fuseRecording(simulated.recording);
    const auto start = std::chrono::steady_clock::now();
    const PreparedScan scan = prepareScan(fused.points, fused.viewpoints, pack.parameters);
    const RegistrationResult r = engine.registerScan(scan, request.options);
    TrialOutcome o;
    o.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    o.room = sim.workspace;
    o.foundRoom = r.workspace;
    o.status = registrationStatusName(r.status);
    o.score = r.score;
    o.margin = r.margin;
    o.runnerUpKind = r.runnerUpKind;
    for (std::size_t c = 0; c < r.candidates.size(); ++c)
      if (r.candidates[c].workspace == sim.workspace) o.truthRank = int(c);
    const PoseError e = poseError(r.T_bim_from_world, simulated.truth.T_bim_from_world);
    o.translationErrorM = e.translationM;
    o.rotationErrorDeg = e.rotationDeg;
    const bool correct = e.translationM < 0.05 && e.rotationDeg < 1.0;
    o.success = r.status == RegistrationStatus::Registered && correct;
    o.falseConfident = r.status == RegistrationStatus::Registered && !correct;
    out.trials.push_back(o);
  }
  return out;
}

}  // namespace plumb
