#include "core/RegistrationBench.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "core/RegisterJob.h"
#include "core/WholeBuildingAblation.h"
#include "desktop/import/ModelImporter.h"
#include "desktop/sim/AsBuiltVariety.h"
#include "desktop/sim/DeviceMesh.h"
#include "desktop/sim/SensorSimulator.h"
#include "headset/capture/ScanFusion.h"
#include "headset/common/AtomicFile.h"
#include "headset/features/Fpfh.h"
#include "headset/pack/PackReader.h"

namespace plumb {
namespace {

void writeF32(const std::string& path, const float* data, std::size_t count) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(count * sizeof(float)));
  if (!out) throw Error(ErrorCode::WriteFailed, path, "cannot write the peer input");
}

void writeCloud(const std::string& prefix, const std::vector<Vec3f>& points,
                const std::vector<Vec3f>* normals, const std::vector<float>* fpfh) {
  writeF32(prefix + "_points.f32", points.empty() ? nullptr : points[0].data(), points.size() * 3);
  if (normals)
    writeF32(prefix + "_normals.f32", normals->empty() ? nullptr : (*normals)[0].data(),
             normals->size() * 3);
  if (fpfh) writeF32(prefix + "_fpfh.f32", fpfh->data(), fpfh->size());
}

void writePeerPack(const Pack& pack, const std::string& folder) {
  std::filesystem::create_directories(folder);
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    const PackLevel& fine = pack.workspaces[w].level(PackLevelId::Fine);
    const PackLevel& base = pack.workspaces[w].level(PackLevelId::Base);
    const std::string prefix = folder + "/ws" + std::to_string(w);
    const std::vector<float> descriptors = dequantizeFpfh(fine.fpfh);
    writeCloud(prefix, fine.points, &fine.normals, &descriptors);
    writeCloud(prefix + "_base", base.points, &base.normals, nullptr);
  }
  std::ofstream(folder + "/index.json")
      << "{\"workspaces\": " << pack.workspaces.size()
      << ", \"fineVoxelM\": " << pack.parameters.fineM << ", \"ransacIterations\": 100000}\n";
}

void writePeerScan(const PreparedScan& scan, const std::string& folder) {
  std::filesystem::create_directories(folder);
  writeCloud(folder + "/scan", scan.fine.points, &scan.fine.normals, &scan.fine.fpfh);
  writeCloud(folder + "/scan_base", scan.base.points, nullptr, nullptr);
}

TrialOutcome runPeer(const QString& script, const QString& pclPeer, const QString& packFolder,
                     const QString& scanFolder, const QString& method) {
  QProcess process;
  if (method == QLatin1String("pcl"))
    process.start(pclPeer, {packFolder, scanFolder});
  else
    process.start(
        QStringLiteral("/usr/bin/python3"),
        {script, packFolder, scanFolder,
         method == QLatin1String("fgr") ? QStringLiteral("fgr") : QStringLiteral("ransac")});
  if (!process.waitForFinished(-1) || process.exitCode() != 0)
    throw Error(ErrorCode::ExternalTool, script.toStdString(),
                "the " + method.toStdString() +
                    " peer failed: " + process.readAllStandardError().toStdString());
  const QJsonObject r = QJsonDocument::fromJson(process.readAllStandardOutput()).object();
  TrialOutcome o;
  o.foundRoom = r.value(QStringLiteral("workspace")).toInt(-1);
  o.status = "registered";
  o.milliseconds = r.value(QStringLiteral("seconds")).toDouble() * 1000;
  o.peakRssMb = r.value(QStringLiteral("peak_rss_mb")).toDouble();
  const QJsonArray t = r.value(QStringLiteral("T")).toArray();
  for (int k = 0; k < 16 && k < t.size(); ++k) o.peerTransform[k] = t[k].toDouble();
  return o;
}

Eigen::Matrix4d peerPose(const TrialOutcome& o, const Pack& pack, const PreparedScan& scan) {
  Eigen::Matrix4f t;
  for (int k = 0; k < 16; ++k) t(k / 4, k % 4) = float(o.peerTransform[k]);
  return bimFromWorld(t, pack.origin, scan.scanFromWorld);
}

}  // namespace

std::string summaryCsv(const std::vector<MethodSummary>& methods) {
  std::string out =
      "method,trials,success_rate,false_confident_rate,median_t_err_m,p95_t_err_m,"
      "median_r_err_deg,p95_r_err_deg,median_ms,p95_ms,peak_rss_mb\n";
  for (const MethodSummary& m : methods) {
    const QJsonObject s = m.json();
    out += m.name;
    for (const char* key :
         {"trials", "success_rate", "false_confident_rate", "median_t_err_m", "p95_t_err_m",
          "median_r_err_deg", "p95_r_err_deg", "median_ms", "p95_ms", "peak_rss_mb"})
      out += "," + QString::number(s.value(QLatin1String(key)).toDouble(), 'g', 8).toStdString();
    out += "\n";
  }
  return out;
}

std::string trialsCsv(const std::vector<MethodSummary>& methods) {
  std::string out =
      "method,trial,room,found_room,status,t_err_m,r_err_deg,ms,success,false_confident,score,"
      "margin,truth_rank,truth_coarse_rank,capture,as_built,twin,twin_named_right,fitness,"
      "coverage,runner_up_kind,runner_up_room,best_only,runner_up_only,plan_structure,firmness\n";
  for (const MethodSummary& m : methods) {
    for (std::size_t k = 0; k < m.trials.size(); ++k) {
      const TrialOutcome& o = m.trials[k];
      out += m.name + "," + std::to_string(k) + "," + std::to_string(o.room) + "," +
             std::to_string(o.foundRoom) + "," + o.status;
      for (double v : {o.translationErrorM, o.rotationErrorDeg, o.milliseconds})
        out += "," + QString::number(v, 'g', 8).toStdString();
      out += std::string(",") + (o.success ? "1" : "0") + "," + (o.falseConfident ? "1" : "0");
      for (double v : {o.score, o.margin}) out += "," + QString::number(v, 'g', 6).toStdString();
      out += "," + std::to_string(o.truthRank) + "," + std::to_string(o.truthCoarseRank) + "," +
             captureKindName(o.capture) + "," + (o.asBuilt ? "mixed" : "none") + "," +
             (o.twin ? "1" : "0") + "," + (o.twinNamedRight ? "1" : "0");
      for (double v : {o.fitness, o.coverage})
        out += "," + QString::number(v, 'g', 6).toStdString();
      out += std::string(",") + runnerUpKindName(o.runnerUpKind) + "," +
             std::to_string(o.runnerUpRoom);
      for (double v : {o.bestOnly, o.runnerUpOnly, o.planStructure, o.firmness})
        out += "," + QString::number(v, 'g', 6).toStdString();
      out += "\n";
    }
  }
  return out;
}

double registerProcessPeakMb(const QString& plumb, const QStringList& arguments) {
  QProcess process;
  process.start(plumb, QStringList{QStringLiteral("register")} + arguments +
                           QStringList{QStringLiteral("--json"), QStringLiteral("--quiet")});
  if (!process.waitForFinished(-1) || process.exitCode() != 0)
    throw Error(ErrorCode::ExternalTool, plumb.toStdString(),
                "plumb register failed: " + process.readAllStandardError().toStdString());
  const QJsonObject r = QJsonDocument::fromJson(process.readAllStandardOutput()).object();
  return r.value(QStringLiteral("peakRssMb")).toDouble();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const auto lo = std::size_t(at);
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (at - double(lo));
}

std::vector<int> trialRooms(const Pack& pack) {
  std::map<std::string, std::pair<std::uint32_t, int>> bySpace;  // most probes, workspace
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w)
    for (const PackSpaceLink& link : pack.workspaces[w].spaces) {
      auto& [probes, workspace] = bySpace[link.globalId];
      if (link.probeCount > probes) {
        probes = link.probeCount;
        workspace = int(w);
      }
    }
  std::vector<int> rooms;
  rooms.reserve(std::max(bySpace.size(), pack.workspaces.size()));
  for (const auto& [space, best] : bySpace) rooms.push_back(best.second);
  if (rooms.empty())
    for (std::size_t w = 0; w < pack.workspaces.size(); ++w) rooms.push_back(int(w));
  return rooms;
}

RandomSweep simulateRandomSweep(const Model& model, const Pack& pack, std::mt19937_64& rng,
                                CaptureKind kind, bool asBuilt) {
  const std::vector<int> rooms = trialRooms(pack);
  SimulationOptions sim;
  sim.workspace = rooms[std::uniform_int_distribution<std::size_t>(0, rooms.size() - 1)(rng)];
  sim.seed = rng();
  drawCapture(kind, sim.seed ^ 0x9E3779B97F4A7C15ull, sim);
  if (asBuilt)
    sim.deviations =
        drawAsBuilt(model, pack, std::size_t(sim.workspace), sim.seed ^ 0xC2B2AE3D27D4EB4Full);
  RandomSweep out;
  out.workspace = sim.workspace;
  out.simulation = simulateSweep(model, pack, sim);
  out.fused = fuseRecording(out.simulation.recording);
  return out;
}

namespace {

/// The stages of the first trial, by name, each with its values over the trials that ran it.
template <class Value>
QJsonObject perStage(const std::vector<TrialOutcome>& trials, const Value& value) {
  QJsonObject out;
  if (trials.empty()) return out;
  for (const RegistrationStage& stage : trials.front().stages) {
    std::vector<const RegistrationStage*> runs;
    for (const TrialOutcome& o : trials)
      for (const RegistrationStage& s : o.stages)
        if (s.name == stage.name) runs.push_back(&s);
    out.insert(QString::fromStdString(stage.name), value(runs));
  }
  return out;
}

/// Each stage's median work of each kind (WorkCount.h).
QJsonObject medianStageWork(const std::vector<TrialOutcome>& trials) {
  return perStage(trials, [](const std::vector<const RegistrationStage*>& runs) {
    QJsonObject kinds;
    for (std::size_t k = 0; k < kWorkKinds; ++k) {
      std::vector<double> values;
      values.reserve(runs.size());
      for (const RegistrationStage* s : runs) values.push_back(double(s->work.counts[k]));
      const double median = quantile(values, 0.5);
      if (median > 0) kinds.insert(QString::fromLatin1(workName(Work(k))), median);
    }
    return kinds;
  });
}

/// Each stage's median time per operation (its work of every kind together), in nanoseconds:
/// with the stage's work, what a device's time per operation scales into its cost.
QJsonObject stageNsPerOperation(const std::vector<TrialOutcome>& trials) {
  return perStage(trials, [](const std::vector<const RegistrationStage*>& runs) {
    std::vector<double> values;
    for (const RegistrationStage* s : runs) {
      std::uint64_t operations = 0;
      for (std::uint64_t c : s->work.counts) operations += c;
      if (operations > 0) values.push_back(1e9 * s->seconds / double(operations));
    }
    return QJsonValue(quantile(values, 0.5));
  });
}

/// A trial's outcome: `r` judged against the sweep's truth (rightPose).
TrialOutcome judgeTrial(const RegistrationResult& r, const PreparedScan& scan,
                        const RandomSweep& sweep, const RegistrationModel& engine, CaptureKind kind,
                        bool asBuilt, double milliseconds) {
  TrialOutcome o;
  o.capture = kind;
  o.asBuilt = asBuilt;
  o.milliseconds = milliseconds;
  o.room = sweep.workspace;
  o.foundRoom = r.workspace;
  o.status = registrationStatusName(r.status);
  o.score = r.score;
  o.margin = r.margin;
  o.runnerUpKind = r.runnerUpKind;
  o.runnerUpRoom = r.runnerUpWorkspace;
  o.fitness = r.fitness;
  o.coverage = r.coverage;
  o.bestOnly = r.bestOnlyShare;
  o.runnerUpOnly = r.runnerUpOnlyShare;
  o.planStructure = scan.structure.weakestShare;
  o.firmness = r.firmness;
  o.stages.push_back({"features", scan.seconds, scan.work});
  o.stages.insert(o.stages.end(), r.stages.begin(), r.stages.end());
  for (std::size_t c = 0; c < r.candidates.size(); ++c) {
    if (r.candidates[c].workspace != sweep.workspace) continue;
    o.truthRank = int(c);
    o.truthCoarseRank = 0;
    for (const RegistrationCandidate& other : r.candidates)
      if (other.coarseFitness > r.candidates[c].coarseFitness) ++o.truthCoarseRank;
  }
  const PoseError e =
      poseError(r.T_bim_from_world, sweep.simulation.truth.T_bim_from_world, scan.headsetWorld);
  o.translationErrorM = e.translationM;
  o.rotationErrorDeg = e.rotationDeg;
  const bool correct = rightPose(e);
  o.success = r.status == RegistrationStatus::Registered && correct;
  o.falseConfident = r.status == RegistrationStatus::Registered && !correct;
  o.twin = !twinsOf(engine.twins(), sweep.workspace).empty();
  for (const TwinAnswer& t : r.twins) {
    const PoseError te =
        poseError(t.T_bim_from_world, sweep.simulation.truth.T_bim_from_world, scan.headsetWorld);
    o.twinNamedRight = o.twinNamedRight || rightPose(te);
  }
  return o;
}

/// `truth` (T_bim_from_world) moved `moveM` in plan in a random direction and turned by up to
/// `turnDeg` either way about the headset's place (`headsetWorld`, world frame).
Eigen::Matrix4d movedPose(const Eigen::Matrix4d& truth, const Vec3d& headsetWorld, double moveM,
                          double turnDeg, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double direction = 2.0 * M_PI * unit(rng);
  const double turn = (2.0 * unit(rng) - 1.0) * turnDeg * M_PI / 180.0;
  return turnedAndMoved(truth, (truth * headsetWorld.homogeneous()).head<3>(), turn,
                        moveM * Vec3d(std::cos(direction), std::sin(direction), 0.0));
}

/// The sweep registered again near an expected pose: the truth moved `moveM` and turned up to
/// the prior's heading; timed from the fused scan, prepared anew without descriptors.
TrialOutcome expectedPoseTrial(const RegistrationModel& engine, const RandomSweep& sweep,
                               const RegistrationBenchRequest& request, CaptureKind kind,
                               double moveM, std::mt19937_64& rng) {
  RegistrationOptions options = request.options;
  PosePrior prior = request.expectedPose;
  prior.T_bim_from_world =
      movedPose(sweep.simulation.truth.T_bim_from_world, meanViewpoint(sweep.fused.viewpoints),
                moveM, prior.headingDeg, rng);
  options.prior.pose = prior;
  const auto start = std::chrono::steady_clock::now();
  const PreparedScan scan = prepareScan(sweep.fused, engine.pack().parameters, options);
  const RegistrationResult r = engine.registerScan(scan, options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return judgeTrial(r, scan, sweep, engine, kind, request.asBuilt, ms);
}

/// The same sweep as the headset's own mesh of the room (DeviceMesh.h: the depth integrated
/// on 5 cm cells, smoothed, holed, a second behind), sampled and registered from it; timed from
/// the fused samples, as the depth trial is from its fused scan.
TrialOutcome meshCaptureTrial(const RegistrationModel& engine, const RandomSweep& sweep,
                              const RegistrationBenchRequest& request, CaptureKind kind,
                              std::uint64_t seed) {
  DeviceMeshOptions device;
  device.seed = seed;
  MeshCapture capture;
  capture.mesh = deviceMeshOf(sweep.simulation.recording, device);
  capture.path = sensorPathOf(sweep.simulation.recording);
  RandomSweep asMesh;
  asMesh.workspace = sweep.workspace;
  asMesh.simulation.truth = sweep.simulation.truth;
  asMesh.fused = fuseMeshCapture(capture);
  const auto start = std::chrono::steady_clock::now();
  const PreparedScan scan = prepareScan(asMesh.fused, engine.pack().parameters, request.options);
  const RegistrationResult r = engine.registerScan(scan, request.options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return judgeTrial(r, scan, asMesh, engine, kind, request.asBuilt, ms);
}

/// Per capture kind tried: its trials and the rate of each outcome.
QJsonObject byCapture(const std::vector<TrialOutcome>& trials) {
  QJsonObject out;
  for (CaptureKind kind :
       {CaptureKind::Standard, CaptureKind::Sweep, CaptureKind::Partial, CaptureKind::Roam}) {
    double count = 0, success = 0, wrong = 0;
    for (const TrialOutcome& o : trials) {
      if (o.capture != kind) continue;
      ++count;
      success += o.success ? 1 : 0;
      wrong += o.falseConfident ? 1 : 0;
    }
    if (count == 0) continue;
    out.insert(QString::fromLatin1(captureKindName(kind)),
               QJsonObject{{"trials", count},
                           {"success_rate", success / count},
                           {"false_confident_rate", wrong / count}});
  }
  return out;
}

}  // namespace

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
    rows.append(
        QJsonObject{{"room", o.room},
                    {"foundRoom", o.foundRoom},
                    {"status", QString::fromStdString(o.status)},
                    {"t_err_m", o.translationErrorM},
                    {"r_err_deg", o.rotationErrorDeg},
                    {"ms", o.milliseconds},
                    {"truthRank", o.truthRank},
                    {"truthCoarseRank", o.truthCoarseRank},
                    {"score", o.score},
                    {"margin", o.margin},
                    {"firmness", o.firmness},
                    {"capture", QString::fromLatin1(captureKindName(o.capture))},
                    {"asBuilt", o.asBuilt},
                    {"twin", o.twin},
                    {"twinNamedRight", o.twinNamedRight},
                    {"runnerUpKind", QString::fromLatin1(runnerUpKindName(o.runnerUpKind))}});
  }
  // The median of each stage the first trial ran (QJsonObject keeps them by name).
  const QJsonObject stageMs =
      perStage(trials, [](const std::vector<const RegistrationStage*>& runs) {
        std::vector<double> values;
        values.reserve(runs.size());
        for (const RegistrationStage* s : runs) values.push_back(1000 * s->seconds);
        return QJsonValue(quantile(values, 0.5));
      });
  const double n = std::max<double>(1, double(trials.size()));
  double twins = 0, twinAnswered = 0, nonTwinSuccess = 0;
  for (const TrialOutcome& o : trials) {
    twins += o.twin ? 1 : 0;
    twinAnswered += o.twin && (o.success || o.twinNamedRight) ? 1 : 0;
    nonTwinSuccess += !o.twin && o.success ? 1 : 0;
  }
  const double nonTwins = double(trials.size()) - twins;
  return QJsonObject{{"median_stage_ms", stageMs},
                     {"median_stage_work", medianStageWork(trials)},
                     {"stage_ns_per_operation", stageNsPerOperation(trials)},
                     {"twin_trials", twins},
                     {"twin_ambiguous_or_right_rate", twins > 0 ? twinAnswered / twins : 0.0},
                     {"non_twin_success_rate", nonTwins > 0 ? nonTwinSuccess / nonTwins : 0.0},
                     {"by_capture", byCapture(trials)},
                     {"trials", double(trials.size())},
                     {"success_rate", double(success) / n},
                     {"false_confident_rate", double(falseConfident) / n},
                     {"median_ms", quantile(ms, 0.5)},
                     {"p95_ms", quantile(ms, 0.95)},
                     {"median_t_err_m", quantile(t, 0.5)},
                     {"p95_t_err_m", quantile(t, 0.95)},
                     {"median_r_err_deg", quantile(r, 0.5)},
                     {"p95_r_err_deg", quantile(r, 0.95)},
                     {"peak_rss_mb", peakRssMb},
                     {"runs", rows}};
}

namespace {

/// The peers' programs exist: the PCL peer is a build target of its own, which the product
/// does not depend on, and Open3D's comes with python3-open3d.
void requirePeers(const RegistrationBenchRequest& request) {
  for (const QString& peer : request.peers) {
    const QString program = peer == QLatin1String("pcl") ? request.pclPeer : request.peerScript;
    if (!QFileInfo::exists(program))
      throw Error(ErrorCode::FileNotFound, program.toStdString(),
                  "the " + peer.toStdString() +
                      " peer is not built (cmake --build --preset release --target "
                      "bench_pcl_peer builds the PCL one)");
  }
}

}  // namespace

std::vector<MethodSummary> runRegistrationTrials(const RegistrationBenchRequest& request,
                                                 const Progress& progress) {
  requirePeers(request);
  const Model model = importModel(request.modelPath.toStdString());
  const Pack pack = readPackFile(request.packPath.toStdString());  // for the simulator and peers
  // The engine as the headset holds it: features in memory, dense levels read per candidate.
  const PackFile engineFile(request.packPath.toStdString(), registrationPackLoad(request.options));
  const RegistrationModel engine(engineFile.pack(), request.options, &engineFile);
  std::unique_ptr<WholeBuildingRegistration> wholeBuilding;
  if (request.wholeBuilding)
    wholeBuilding = std::make_unique<WholeBuildingRegistration>(engineFile.pack(), request.options,
                                                                &engineFile);
  std::mt19937_64 rng(request.seed);
  std::vector<MethodSummary> methods(1);
  methods[0].name = request.wholeBuilding ? "whole-building" : "plumb";
  for (const QString& peer : request.peers) {
    methods.emplace_back();
    methods.back().name = peer.toStdString();
  }
  const std::size_t expected = methods.size();
  if (request.expectedPoseTrials) {
    methods.push_back({"expected", {}, 0});
    methods.push_back({"expected-off", {}, 0});
  }
  const std::size_t meshMethod = methods.size();
  if (request.meshCaptures) methods.push_back({"mesh", {}, 0});
  std::mt19937_64 priorRng(request.seed + 1);  // the trials stay those of a run without priors
  MethodSummary& out = methods[0];             // taken once the vector no longer grows
  const QString packFolder = QDir(request.workFolder).filePath(QStringLiteral("pack"));
  if (!request.peers.isEmpty()) writePeerPack(pack, packFolder.toStdString());
  for (int k = 0; k < request.trials; ++k) {
    progress.update("registration trials", double(k) / request.trials);
    const CaptureKind kind = request.captures[std::size_t(k) % request.captures.size()];
    const RandomSweep sweep = simulateRandomSweep(model, pack, rng, kind, request.asBuilt);
    const Simulation& simulated = sweep.simulation;
    const FusedScan& fused = sweep.fused;
    const auto start = std::chrono::steady_clock::now();
    const PreparedScan scan = prepareScan(fused, pack.parameters, request.options);
    RegistrationResult r;
    if (wholeBuilding) {
      const WholeBuildingRegistration::Result w = wholeBuilding->registerScan(scan);
      r.status = RegistrationStatus::Registered;  // it answers with confidence
      r.workspace = w.workspace;
      r.T_bim_from_world = w.T_bim_from_world;
    } else {
      r = engine.registerScan(scan, request.options);
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const TrialOutcome o = judgeTrial(r, scan, sweep, engine, kind, request.asBuilt, ms);
    out.trials.push_back(o);
    if (request.expectedPoseTrials) {
      progress.update("near an expected pose", double(k) / request.trials);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const double radius = request.expectedPose.radiusM;
      methods[expected].trials.push_back(expectedPoseTrial(
          engine, sweep, request, kind, radius * std::sqrt(unit(priorRng)), priorRng));
      methods[expected + 1].trials.push_back(expectedPoseTrial(
          engine, sweep, request, kind, radius * (2.0 + 2.0 * unit(priorRng)), priorRng));
    }
    if (request.meshCaptures) {
      progress.update("as the headset's mesh", double(k) / request.trials);
      methods[meshMethod].trials.push_back(
          meshCaptureTrial(engine, sweep, request, kind, request.seed + std::uint64_t(k)));
    }
    if (k < request.memoryTrials && !request.plumbExecutable.isEmpty() && !wholeBuilding) {
      progress.update("engine memory", double(k) / request.trials);
      const QString session = QDir(request.workFolder).filePath(QStringLiteral("session%1").arg(k));
      writeRecording(simulated.recording, session.toStdString());
      // With the truth beside it, a trial can be looked into: plumb review --pose-file.
      writeFileAtomically(QDir(session).filePath(QStringLiteral("truth.json")).toStdString(),
                          simulated.truthJson());
      out.peakRssMb =
          std::max(out.peakRssMb, registerProcessPeakMb(request.plumbExecutable,
                                                        {QStringLiteral("--pack"), request.packPath,
                                                         QStringLiteral("--session"), session}));
    }
    if (k < request.peerTrials && !request.peers.isEmpty()) {
      const QString scanFolder =
          QDir(request.workFolder).filePath(QStringLiteral("trial%1").arg(k));
      writePeerScan(scan, scanFolder.toStdString());
      for (std::size_t m = 1; m < methods.size(); ++m) {
        progress.update("peer " + methods[m].name, double(k) / request.trials);
        TrialOutcome p = runPeer(request.peerScript, request.pclPeer, packFolder, scanFolder,
                                 QString::fromStdString(methods[m].name));
        p.room = sweep.workspace;
        p.capture = kind;
        p.twin = o.twin;
        p.asBuilt = request.asBuilt;
        const PoseError pe =
            poseError(peerPose(p, pack, scan), simulated.truth.T_bim_from_world, scan.headsetWorld);
        p.translationErrorM = pe.translationM;
        p.rotationErrorDeg = pe.rotationDeg;
        const bool right = rightPose(pe);
        p.success = right;
        p.falseConfident = !right;  // the peers always answer with confidence
        methods[m].peakRssMb = std::max(methods[m].peakRssMb, p.peakRssMb);
        methods[m].trials.push_back(p);
      }
    }
  }
  return methods;
}

}  // namespace plumb
