#include "core/RegisterJob.h"

#include "core/MarkerReplay.h"
#include "core/PoseFile.h"
#include "headset/markers/HybridRegistration.h"

#include "core/ProcessMemory.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <chrono>
#include <memory>

#include <tbb/global_control.h>

#include "headset/capture/MeshCapture.h"
#include "headset/capture/RecordingText.h"
#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"
#include "headset/session/RegistrationRecords.h"
#include "headset/session/SessionLog.h"

namespace plumb {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

std::optional<Eigen::Matrix4d> sessionTruthPose(const QString& folder) {
  QFile file(QDir(folder).filePath(QStringLiteral("truth.json")));
  if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
  return poseFromJson(QJsonDocument::fromJson(file.readAll()).object(), nullptr);
}

int workspaceNamed(const Pack& pack, const QString& text, const std::string& packPath) {
  const int count = int(pack.workspaces.size());
  bool isIndex = false;
  const int index = text.toInt(&isIndex);
  if (isIndex && index >= 0 && index < count) return index;
  std::string names;
  for (int w = 0; w < count; ++w) {
    const std::string& name = pack.workspaces[std::size_t(w)].name;
    if (!isIndex && QString::fromStdString(name) == text) return w;
    names += (w > 0 ? ", " : "") + name;
  }
  throw Error(ErrorCode::InvalidArgument, packPath,
              "the pack '" + packPath + "' has no workspace '" + text.toStdString() +
                  "': give an index from 0 to " + std::to_string(count - 1) +
                  " or one of its names (" + names + ")");
}

RegistrationOptions requestOptions(const RegisterRequest& request, const Pack& pack) {
  RegistrationOptions options = request.options;
  if (!request.workspace.isEmpty())
    options.prior.workspaces.push_back(
        workspaceNamed(pack, request.workspace, request.packPath.toStdString()));
  if (!request.near.isEmpty())
    options.prior.near = workspaceNamed(pack, request.near, request.packPath.toStdString());
  return options;
}

std::shared_ptr<void> limitThreads(int threads) {
  if (threads <= 0) return nullptr;
  return std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               std::size_t(threads));
}

bool rightPose(const PoseError& e) {
  return e.translationM < 0.05 && e.rotationDeg < 1.0;
}

SessionRegistration registerFusedScan(const RegistrationModel& model, FusedScan fused,
                                      double fuseSeconds, const RegistrationOptions& options,
                                      const Progress& progress) {
  SessionRegistration out;
  out.fused = std::move(fused);
  out.fuseSeconds = fuseSeconds;
  progress.update("describing the scan", 0.0);
  out.scan = prepareScan(out.fused, model.pack().parameters, options);
  out.result = model.registerScan(out.scan, options, progress);
  return out;
}

QJsonObject workJson(const WorkTally& work) {
  QJsonObject out;
  for (std::size_t k = 0; k < kWorkKinds; ++k)
    if (work.counts[k] > 0)
      out.insert(QString::fromLatin1(workName(Work(k))), double(work.counts[k]));
  return out;
}

QJsonObject registrationJson(const SessionRegistration& s, const Pack& pack) {
  const RegistrationResult& r = s.result;
  QJsonObject stages{{"fuse", s.fuseSeconds}, {"features", s.scan.seconds}};
  for (const RegistrationStage& st : r.stages)
    stages.insert(QString::fromStdString(st.name), st.seconds);
  stages.insert(QStringLiteral("registration"), s.scan.seconds + r.totalSeconds);
  // The work of each stage: what a device's time per unit of work turns into its cost.
  QJsonObject work{{"fuse", workJson(s.fuseWork)}, {"features", workJson(s.scan.work)}};
  for (const RegistrationStage& st : r.stages)
    work.insert(QString::fromStdString(st.name), workJson(st.work));
  QJsonArray candidates;
  for (std::size_t k = 0; k < r.candidates.size() && k < 10; ++k) {
    const RegistrationCandidate& c = r.candidates[k];
    candidates.append(QJsonObject{
        {"workspace", c.workspace},
        {"name", QString::fromStdString(pack.workspaces[std::size_t(c.workspace)].name)},
        {"coarseFitness", c.coarseFitness},
        {"fineFitness", c.fineFitness},
        {"fineCoverage", c.fineCoverage},
        {"fineScore", c.fineScore}});
  }
  QJsonArray missing;
  for (double h : s.fused.missingHeadingsDeg(FusionOptions{}.sectorMinPoints)) missing.append(h);
  QJsonArray twins;  // with a twin room: every room it fits, with its pose
  for (const TwinAnswer& t : r.twins)
    twins.append(QJsonObject{{"workspace", t.workspace},
                             {"workspaceName", QString::fromStdString(t.workspaceName)},
                             {"T_bim_from_world", rowMajor(t.T_bim_from_world)}});
  QJsonObject json{
      {"status", QString::fromLatin1(registrationStatusName(r.status))},
      {"workspace", r.workspace},
      {"workspaceName", QString::fromStdString(r.workspaceName)},
      {"T_bim_from_world", rowMajor(r.T_bim_from_world)},
      {"fitness", r.fitness},
      {"inlierRmse", r.inlierRmse},
      {"margin", r.margin},
      {"firmness", r.firmness},
      {"runnerUp", QJsonObject{{"kind", QString::fromLatin1(runnerUpKindName(r.runnerUpKind))},
                               {"workspace", r.runnerUpWorkspace},
                               {"fitness", r.runnerUpFitness},
                               {"bestOnlyShare", r.bestOnlyShare},
                               {"runnerUpOnlyShare", r.runnerUpOnlyShare}}},
      {"reason", QString::fromStdString(r.reason)},
      {"guidance", QString::fromStdString(r.guidance)},
      {"twins", twins},
      {"secondsPerStage", stages},
      {"workPerStage", work},
      {"candidates", candidates},
      {"scan", QJsonObject{{"frames", double(s.fused.framesUsed)},
                           {"fusedPoints", double(s.fused.points.size())},
                           {"basePoints", double(s.scan.base.points.size())},
                           {"finePoints", double(s.scan.fine.points.size())},
                           {"coarsePoints", double(s.scan.coarse.points.size())},
                           {"missingHeadingsDeg", missing},
                           {"planStructure", s.scan.structure.weakestShare}}},
  };
  if (r.searchedNearPrior)
    json.insert(QStringLiteral("fromExpectedPose"),
                QJsonObject{{"movedM", r.priorMovedM}, {"turnedDeg", r.priorTurnedDeg}});
  return json;
}

QJsonArray rowMajor(const Eigen::Matrix4d& m) {
  QJsonArray a;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a.append(m(r, c));
  return a;
}

const char* alignmentMethodName(AlignmentMethod method) {
  switch (method) {
    case AlignmentMethod::Markers:
      return "markers";
    case AlignmentMethod::Hybrid:
      return "hybrid";
    case AlignmentMethod::ByHand:
      return "manual";
    case AlignmentMethod::Geometry:
      break;
  }
  return "geometry";
}

void recordRegistration(const QString& sessionFolder, const RegistrationResult& r,
                        AlignmentMethod method) {
  SessionLogWriter(QDir(sessionFolder).filePath(QString::fromLatin1(kSessionLogName)).toStdString())
      .append(registrationRecord(r, alignmentMethodName(method)));
}

void compareWithTruth(const QString& sessionFolder, RegisterOutcome& outcome) {
  const auto truth = sessionTruthPose(sessionFolder);
  if (!truth) return;
  outcome.errorToTruth = poseError(outcome.registration.result.T_bim_from_world, *truth,
                                   outcome.registration.scan.headsetWorld);
  outcome.summary.insert(QStringLiteral("errorToTruth"),
                         QJsonObject{{"translationM", outcome.errorToTruth->translationM},
                                     {"rotationDeg", outcome.errorToTruth->rotationDeg}});
}

namespace {

bool holdsMeshCapture(const QString& sessionFolder) {
  const std::string folder = sessionFolder.toStdString();
  return !QFile::exists(QDir(sessionFolder).filePath(QString::fromLatin1(recording::kTarName))) &&
         !meshCaptureFile(folder).empty();
}

FusedScan fuseSessionCapture(const RegisterRequest& request, RegisterOutcome& out,
                             double& readSeconds, const Progress& progress) {
  progress.update("reading recording", 0.0);
  const auto readStart = Clock::now();
  if (holdsMeshCapture(request.sessionFolder)) {
    // The headset's own mesh of the room, sampled and fused as depth is.
    const MeshCapture mesh = readMeshCapture(request.sessionFolder.toStdString());
    readSeconds = secondsSince(readStart);
    progress.update("sampling the mesh", 0.0);
    out.captureKind = QStringLiteral("mesh");
    return fuseMeshCapture(mesh, request.fusion);
  }
  // Opening lists the frames; each is read when it is fused and dropped after, as the headset
  // fuses frames while they arrive, so a long recording is never held whole.
  // A recording kept for the caller (Studio's timeline) is read whole once and fused from memory.
  const RecordingReader recording(request.sessionFolder.toStdString());
  if (request.keepRecording)
    out.recording = std::make_shared<Recording>(recording.readAll(progress));
  readSeconds = secondsSince(readStart);
  progress.update("fusing depth frames", 0.0);
  out.recordingWarnings = recording.warnings();
  return out.recording ? fuseRecording(*out.recording, request.fusion)
                       : fuseRecording(recording, request.fusion, progress);
}

}  // namespace

RegisterOutcome runRegister(const RegisterRequest& request, const Progress& progress) {
  const std::shared_ptr<void> threads = limitThreads(request.threads);
  progress.update("reading pack", 0.0);
  const auto start = Clock::now();
  // As the headset does: the features in memory, each candidate room's dense level read when
  // it is refined.
  const PackFile file(request.packPath.toStdString(), registrationPackLoad(request.options));
  const Pack& pack = file.pack();
  const double packSeconds = secondsSince(start);
  const RegistrationOptions options = requestOptions(request, pack);
  const RegistrationModel model(pack, options, &file);
  RegisterOutcome out;
  double readSeconds = 0;
  const auto fuseStart = Clock::now();
  const WorkTally workBeforeFuse = workSoFar();
  FusedScan fused = fuseSessionCapture(request, out, readSeconds, progress);
  const double fuseSeconds = secondsSince(fuseStart) - readSeconds;
  const WorkTally fuseWork = workSoFar() - workBeforeFuse;
  out.registration = registerFusedScan(model, std::move(fused), fuseSeconds, options, progress);
  out.registration.fuseWork = fuseWork;
  int markerRoom = -1;  // the markers' room, and its base level once read
  std::shared_ptr<const PackLevel> markerRoomBase;
  if (request.useMarkers && !pack.markers.empty()) {
    const MarkerReplay markers = replayMarkers(request.sessionFolder, pack.markers, progress);
    if (markers.pose.found) {
      RegistrationResult& r = out.registration.result;
      HybridRoom room;
      room.workspace = markerWorkspace(pack.markers, markers.pose);
      if (room.workspace < 0) room.workspace = r.workspace;
      if (room.workspace >= 0) {
        markerRoom = room.workspace;
        markerRoomBase = std::make_shared<const PackLevel>(
            file.readLevel(std::size_t(room.workspace), PackLevelId::Base));
        room.base = markerRoomBase.get();
      }
      room.origin = pack.origin;
      room.baseM = pack.parameters.baseM;
      const HybridPose hybrid =
          combineWithMarkers(room, out.registration.scan, r, markers.pose, options);
      out.method = hybrid.method == PoseMethod::Hybrid    ? AlignmentMethod::Hybrid
                   : hybrid.method == PoseMethod::Markers ? AlignmentMethod::Markers
                                                          : AlignmentMethod::Geometry;
      r.status = RegistrationStatus::Registered;
      r.T_bim_from_world = hybrid.T_bim_from_world;
      if (hybrid.workspace >= 0) {
        r.workspace = hybrid.workspace;
        r.workspaceName = pack.workspaces[std::size_t(hybrid.workspace)].name;
      }
      r.fitness = hybrid.fitness;
      r.inlierRmse = hybrid.inlierRmse;
      r.reason = hybrid.reason;
    }
    out.markers = markers.summary;
  }
  out.summary = registrationJson(out.registration, pack);
  out.summary.insert(QStringLiteral("method"), QLatin1String(alignmentMethodName(out.method)));
  out.summary.insert(QStringLiteral("capture"), out.captureKind);
  if (!options.prior.workspaces.empty()) {
    QJsonArray searched;
    for (int w : options.prior.workspaces)
      searched.append(QString::fromStdString(pack.workspaces[std::size_t(w)].name));
    out.summary.insert(QStringLiteral("searchedWorkspaces"), searched);
  }
  if (!out.markers.isEmpty()) out.summary.insert(QStringLiteral("markers"), out.markers);
  out.packOrigin = pack.origin;
  out.packParameters = pack.parameters;
  out.options = options;
  const int kept = request.keepWorkspace             ? *request.keepWorkspace
                   : request.keepRegisteredWorkspace ? out.registration.result.workspace
                                                     : -1;
  if (request.keepWorkspace && (kept < 0 || std::size_t(kept) >= pack.workspaces.size()))
    throw Error(ErrorCode::InvalidArgument, request.packPath.toStdString(),
                "the pack has no room " + std::to_string(kept + 1) + " to align in");
  if (kept >= 0) {
    const PackWorkspace& room = pack.workspaces[std::size_t(kept)];
    out.keptWorkspace = kept;
    out.keptWorkspaceName = room.name;
    out.keptWorkspaceProbes = room.probes;
    // The markers' room was read already when it is the one kept.
    out.keptBase = markerRoom == kept ? markerRoomBase
                                      : std::make_shared<const PackLevel>(
                                            file.readLevel(std::size_t(kept), PackLevelId::Base));
  }
  QJsonObject stages = out.summary.value(QStringLiteral("secondsPerStage")).toObject();
  stages.insert(QStringLiteral("readPack"), packSeconds);
  stages.insert(QStringLiteral("modelIndex"), model.buildSeconds());  // includes twins
  stages.insert(QStringLiteral("twins"), model.twinSeconds());
  stages.insert(QStringLiteral("readRecording"), readSeconds);
  out.summary.insert(QStringLiteral("secondsPerStage"), stages);
  out.summary.insert(QStringLiteral("peakRssMb"), peakRssMb());
  QJsonArray warnings;
  for (const std::string& w : out.recordingWarnings) warnings.append(QString::fromStdString(w));
  out.summary.insert(QStringLiteral("recordingWarnings"), warnings);
  if (request.recordToLog)
    recordRegistration(request.sessionFolder, out.registration.result, out.method);
  compareWithTruth(request.sessionFolder, out);
  return out;
}

}  // namespace plumb
