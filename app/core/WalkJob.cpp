#include "core/WalkJob.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/ProcessMemory.h"
#include "core/RegistrationBench.h"
#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"
#include "headset/registration/WalkTracker.h"
#include "headset/session/RegistrationRecords.h"
#include "headset/session/SessionLog.h"

namespace plumb {
namespace {

Eigen::Matrix4d matrixFromRowMajor(const nlohmann::json& values) {
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) m(k / 4, k % 4) = values.at(std::size_t(k)).get<double>();
  return m;
}

/// A FILETIME for JSON: as a decimal string, since a JSON number (a double) loses it.
QString stamp(std::uint64_t timestamp) {
  return QString::number(qulonglong(timestamp));
}

QJsonObject attemptJson(const WalkAttempt& a) {
  return {{"frame", double(a.frame)},
          {"firstFrame", double(a.firstFrame)},
          {"timestamp", stamp(a.timestamp)},
          {"why", QString::fromStdString(a.why)},
          {"kidnapped", a.kidnapped},
          {"accepted", a.accepted},
          {"status", QLatin1String(registrationStatusName(a.status))},
          {"reason", QString::fromStdString(a.reason)},
          {"workspace", a.workspace},
          {"workspaceName", QString::fromStdString(a.workspaceName)},
          {"fitness", a.fitness},
          {"inlierRmse", a.inlierRmse},
          {"score", a.score},
          {"coverage", a.coverage},
          {"firmness", a.firmness},
          {"movedM", a.movedM},
          {"turnedDeg", a.turnedDeg},
          {"walkedM", a.walkedM},
          {"ms", a.seconds * 1000},
          {"fuseMs", a.fuseSeconds * 1000},
          {"prepareMs", a.prepareSeconds * 1000}};
}

QJsonObject accuracyJson(const WalkAccuracy& a) {
  QJsonArray attempts;
  for (const PoseError& e : a.attemptErrors)
    attempts.append(QJsonObject{{"translationM", e.translationM}, {"rotationDeg", e.rotationDeg}});
  return {{"attempts", attempts},
          {"rooms_entered", a.roomsEntered},
          {"rooms_without_pose", a.roomsWithoutPose},
          {"median_room_t_err_m", quantile(a.roomTErrM, 0.5)},
          {"p95_room_t_err_m", quantile(a.roomTErrM, 0.95)},
          {"median_room_r_err_deg", quantile(a.roomRErrDeg, 0.5)},
          {"median_review_t_err_m", quantile(a.reviewTErrM, 0.5)},
          {"p95_review_t_err_m", quantile(a.reviewTErrM, 0.95)},
          {"registrations", a.registrations},
          {"wrong_registrations", a.wrongRegistrations}};
}

QJsonObject walkJson(const WalkRegistration& w) {
  QJsonArray attempts, segments, rooms, breaks;
  for (const WalkAttempt& a : w.attempts) attempts.append(attemptJson(a));
  for (const WalkSegment& s : w.segments)
    segments.append(QJsonObject{{"firstFrame", double(s.firstFrame)},
                                {"lastFrame", double(s.lastFrame)},
                                {"from", stamp(w.odometry.timestamps[s.firstFrame])},
                                {"to", stamp(w.odometry.timestamps[s.lastFrame])},
                                {"attempt", double(s.attempt)},
                                {"driftBoundM", s.driftBoundM},
                                {"T_bim_from_world", rowMajor(s.T_bim_from_world)}});
  for (const WalkRoomVisit& r : w.rooms)
    rooms.append(QJsonObject{{"workspace", r.workspace},
                             {"name", QString::fromStdString(r.name)},
                             {"frame", double(r.frame)},
                             {"timestamp", stamp(r.timestamp)}});
  for (const TrackingBreak& b : w.odometry.breaks)
    breaks.append(QJsonObject{{"frame", double(b.frame)},
                              {"timestamp", stamp(b.timestamp)},
                              {"why", QString::fromStdString(b.why)}});
  QJsonObject j{{"walk", true},
                {"frames", double(w.odometry.timestamps.size())},
                {"lengthM", w.odometry.walkedM.empty() ? 0.0 : w.odometry.walkedM.back()},
                {"registrations", double(w.accepted())},
                {"attempts", attempts},
                {"segments", segments},
                {"rooms", rooms},
                {"breaks", breaks},
                {"seconds", w.seconds}};
  if (!w.segments.empty())
    j.insert(QStringLiteral("T_bim_from_world"), rowMajor(w.segments.back().T_bim_from_world));
  return j;
}

/// Every registration of the walk, as the session log keeps them: one "walk registration"
/// record each, accepted or not, with why it was made and where along the walk.
void recordWalkRegistrations(const QString& sessionFolder, const WalkRegistration& w) {
  SessionLogWriter log(
      QDir(sessionFolder).filePath(QString::fromLatin1(kSessionLogName)).toStdString());
  for (const WalkAttempt& a : w.attempts) log.append(walkAttemptRecord(a));
}

}  // namespace

const Eigen::Matrix4d* WalkTruthPoses::at(std::uint64_t timestamp) const {
  const auto it = std::lower_bound(timestamps.begin(), timestamps.end(), timestamp);
  if (it == timestamps.end() || *it != timestamp) return nullptr;
  return &poses[std::size_t(it - timestamps.begin())];
}

std::optional<WalkTruthPoses> readWalkTruth(const QString& folder) {
  const std::string path = QDir(folder).filePath(QStringLiteral("truth.json")).toStdString();
  std::ifstream in(path);
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("framePoses")) return std::nullopt;
  WalkTruthPoses truth;
  try {
    for (const nlohmann::json& p : j.at("framePoses")) {
      if (!p.at("timestamp").is_number_unsigned())
        throw Error(ErrorCode::Corrupt, path, "a framePoses timestamp is not an integer");
      truth.timestamps.push_back(p.at("timestamp").get<std::uint64_t>());
      truth.poses.push_back(matrixFromRowMajor(p.at("T_bim_from_world")));
      truth.workspaces.push_back(p.value("workspace", -1));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::Corrupt, path, std::string("bad framePoses: ") + e.what());
  }
  if (!std::is_sorted(truth.timestamps.begin(), truth.timestamps.end()))
    throw Error(ErrorCode::Corrupt, path, "the framePoses are not in timestamp order");
  return truth;
}

WalkAccuracy walkAccuracy(const WalkRegistration& walk, const WalkTruthPoses& truth, bool single) {
  WalkAccuracy out;
  const auto first = std::find_if(walk.attempts.begin(), walk.attempts.end(),
                                  [](const WalkAttempt& a) { return a.accepted; });
  const WalkOdometry& odo = walk.odometry;
  const auto truthRoom = [&](std::size_t f) {
    const auto it =
        std::lower_bound(truth.timestamps.begin(), truth.timestamps.end(), odo.timestamps[f]);
    return it == truth.timestamps.end()
               ? -1
               : truth.workspaces[std::size_t(it - truth.timestamps.begin())];
  };
  for (std::size_t f = 0; f < odo.timestamps.size(); ++f) {
    const Eigen::Matrix4d* right = truth.at(odo.timestamps[f]);
    if (!right) continue;
    std::optional<Eigen::Matrix4d> pose;
    if (!single)
      pose = walk.live(f);
    else if (first != walk.attempts.end() && f >= first->frame)
      pose = first->T_bim_from_world;
    if (!single)
      if (const std::optional<Eigen::Matrix4d> review = walk.review(f))
        out.reviewTErrM.push_back(poseError(*review, *right, odo.heads[f]).translationM);
    if (f == 0 || truthRoom(f) == truthRoom(f - 1) || truthRoom(f) < 0) continue;
    ++out.roomsEntered;
    if (!pose) {
      ++out.roomsWithoutPose;
      continue;
    }
    const PoseError e = poseError(*pose, *right, odo.heads[f]);
    out.roomTErrM.push_back(e.translationM);
    out.roomRErrDeg.push_back(e.rotationDeg);
  }
  for (const WalkAttempt& a : walk.attempts) {
    const Eigen::Matrix4d* truthThere = truth.at(a.timestamp);
    out.attemptErrors.push_back(truthThere
                                    ? poseError(a.T_bim_from_world, *truthThere, odo.heads[a.frame])
                                    : PoseError{-1, -1});
    if (single ? a.kidnapped : !a.kidnapped) out.registerMs.push_back(1000 * a.seconds);
    if (!a.accepted || (single && &a != &*first)) continue;
    ++out.registrations;
    const Eigen::Matrix4d* right = truth.at(a.timestamp);
    if (right && !rightPose(poseError(a.T_bim_from_world, *right, odo.heads[a.frame])))
      ++out.wrongRegistrations;
  }
  return out;
}

namespace {

/// The walk `reader` holds, fed frame by frame as the headset walks it: each frame's images
/// read once, in order, and kept by the tracker while a window may reach them.
WalkRegistration registerAsWalked(const RecordingReader& reader, const RegistrationModel& model,
                                  const RegistrationOptions& options,
                                  const WalkTrackingOptions& walk, const FusionOptions& fusion,
                                  const Progress& progress) {
  WalkTracker tracker(model, options, walk, fusion, reader.lut(), reader.rig2cam());
  const std::size_t n = reader.frameCount();
  for (std::size_t f = 0; f < n; ++f) {
    progress.update("registering the walk", double(f) / double(n));
    tracker.addFrame(reader.frame(f));
  }
  return tracker.finish();
}

}  // namespace

RegisterWalkOutcome runRegisterWalk(const RegisterRequest& request, const WalkTrackingOptions& walk,
                                    const Progress& progress) {
  const std::shared_ptr<void> threads = limitThreads(request.threads);
  progress.update("reading pack", 0.0);
  const PackFile file(request.packPath.toStdString(), registrationPackLoad(request.options));
  const Pack& pack = file.pack();
  // The room named is where the walk starts (WalkRegistration searches it for the start only).
  const RegistrationOptions options = requestOptions(request, pack);
  const RegistrationModel model(pack, options, &file);
  const RecordingReader recording(request.sessionFolder.toStdString());
  RegisterWalkOutcome out;
  out.walk = request.walkAsWalked
                 ? registerAsWalked(recording, model, options, walk, request.fusion, progress)
                 : registerWalk(recording, model, options, walk, request.fusion, progress);
  out.summary = walkJson(out.walk);
  if (request.recordToLog) recordWalkRegistrations(request.sessionFolder, out.walk);
  out.rooms = std::make_shared<const RoomLocator>(pack);
  out.packOrigin = pack.origin;
  for (const PackWorkspace& w : pack.workspaces) out.workspaceNames.push_back(w.name);
  if (const std::optional<WalkTruthPoses> truth = readWalkTruth(request.sessionFolder)) {
    out.accuracy = walkAccuracy(out.walk, *truth, !walk.reregister);
    out.summary.insert(QStringLiteral("errorToTruth"), accuracyJson(*out.accuracy));
  }
  out.summary.insert(QStringLiteral("peakRssMb"), peakRssMb());
  return out;
}

}  // namespace plumb
