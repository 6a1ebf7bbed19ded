#include "service/HeadsetApp.h"

#include <sys/stat.h>

#include <ctime>
#include <fstream>

#include "core/ErrorText.h"
#include "core/SimulateJob.h"
#include "headset/capture/Recording.h"
#include "headset/capture/RecordingReader.h"
#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"
#include "headset/common/Sha256.h"
#include "headset/common/UtcTime.h"
#include "headset/pack/PackReader.h"
#include "headset/session/SessionLog.h"
#include "headset/session/SessionManifest.h"
#include "service/EngineCalls.h"
#include "service/HeadsetStatus.h"

namespace plumb::service {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kPackHistory = 20;

std::string message(const std::exception& e) {
  if (const auto* error = dynamic_cast<const Error*>(&e)) return userMessage(*error).toStdString();
  return e.what();
}

/// `text` with every `path` in it written as `as`: status.json names no absolute device paths.
std::string withPathAs(std::string text, const fs::path& path, const std::string& as) {
  const std::string absolute = path.string();
  for (std::size_t at = text.find(absolute); !absolute.empty() && at != std::string::npos;
       at = text.find(absolute, at + as.size()))
    text.replace(at, absolute.size(), as);
  return text;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "size:mtime" of a file: what the app has already looked at.
std::string fileStamp(const fs::path& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return {};
  return std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

/// The request's number `key` (`fallback` when absent), within [low, high]; otherwise an error
/// naming the request and the field.
double requestNumber(const json& request, const char* key, double fallback, double low, double high,
                     const fs::path& requestPath) {
  if (!request.contains(key)) return fallback;
  const json& value = request[key];
  if (!value.is_number() || value.get<double>() < low || value.get<double>() > high)
    throw Error(ErrorCode::FileUnreadable, requestPath.string(),
                std::string("\"") + key + "\" is a number from " + std::to_string((long long)low) +
                    " to " + std::to_string((long long)high));
  return value.get<double>();
}

std::string sessionStamp() {
  return utcNowFormatted("%Y-%m-%d-%H%M%S");
}

// Copies `from` to `to` and returns the hex SHA-256 of the bytes written, in one pass.
std::string copyHashing(const fs::path& from, const fs::path& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw Error(ErrorCode::FileNotFound, from.string(), "cannot open the upload");
  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  Sha256 hash;
  std::vector<char> buffer(1 << 20);
  while (in && out) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    const auto got = std::size_t(in.gcount());
    hash.update(buffer.data(), got);
    out.write(buffer.data(), std::streamsize(got));
  }
  out.flush();
  if (!out || in.bad()) throw Error(ErrorCode::WriteFailed, to.string(), "cannot copy the pack");
  return Sha256::toHex(hash.finish());
}

}  // namespace

HeadsetApp::HeadsetApp(HeadsetAppConfig config) : config_(std::move(config)) {
  for (const char* folder : {"packs", "sessions", "requests", "active"})
    fs::create_directories(config_.localState / folder);
  fs::create_directories(config_.workFolder);
  // The status of the last run, when its active pack is still there and intact.
  status_ = {{"app", "Plumb"},
             {"version", PLUMB_VERSION_STRING},
             {"activePack", nullptr},
             {"lastSession", nullptr},
             {"packs", json::array()},
             {"engine", {{"state", "idle"}}},
             {"scriptedSessions", !config_.sceneModel.isEmpty()}};
  status_ = loadHeadsetStatus(config_.localState, std::move(status_));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    writeStatus();
    queue_.push_back(config_.localState / "packs");
    queue_.push_back(config_.localState / "requests");
  }
  worker_ = std::thread([this] { run(); });
}

HeadsetApp::~HeadsetApp() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void HeadsetApp::filesChanged(const fs::path& folder) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(folder);
  }
  wake_.notify_all();
}

void HeadsetApp::waitUntilIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return queue_.empty() && !busy_; });
}

json HeadsetApp::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void HeadsetApp::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    const fs::path folder = queue_.front();
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    try {
      if (folder == config_.localState / "packs") scanPacks();
      if (folder == config_.localState / "requests") scanRequests();
    } catch (const std::exception& e) {
      // Whatever went wrong, the app stays up and says so; the next change is looked at anew.
      setEngine({{"state", "idle"}, {"lastError", said(e)}});
    }
    lock.lock();
    busy_ = false;
    if (queue_.empty()) idle_.notify_all();
  }
}

void HeadsetApp::scanPacks() {
  std::vector<fs::path> uploads;
  for (const auto& entry : fs::directory_iterator(config_.localState / "packs")) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || endsWith(name, kPackUploadSuffix)) continue;
    const std::string stamp = fileStamp(entry.path());
    if (seenPacks_[name] == stamp) continue;
    seenPacks_[name] = stamp;
    uploads.push_back(entry.path());
  }
  for (const fs::path& upload : uploads) activate(upload);
}

void HeadsetApp::activate(const fs::path& upload) {
  setEngineState("validating pack");
  const std::string name = upload.filename().string();
  json verdict = {{"file", name}, {"at", utcNow()}};
  const fs::path activeFolder = config_.localState / "active";
  const fs::path copy = activeFolder / (".incoming-" + name);
  try {
    // Verify the app's own copy, not the upload (which a later upload may replace meanwhile).
    const std::string sha256 = copyHashing(upload, copy);
    verdict["sha256"] = sha256;
    const Pack pack = readPackFile(copy.string());  // format, version, every hash
    const std::string activeName = sha256.substr(0, 16) + ".plumbpack";
    fs::rename(copy, activeFolder / activeName);
    json active = activePackRecord(activeName, sha256, pack);
    active["uploadedAs"] = name;
    active["activatedAt"] = utcNow();
    verdict["verdict"] = "active";
    std::lock_guard<std::mutex> lock(mutex_);
    status_["activePack"] = active;
    status_["packs"].push_back(verdict);
    writeStatus();
    // Only now, with status.json naming the new pack, do older copies go.
    for (const auto& entry : fs::directory_iterator(activeFolder))
      if (entry.path().filename() != activeName) fs::remove(entry.path());
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(copy, ec);
    verdict["verdict"] = "refused";
    verdict["reason"] = said(e);
    std::lock_guard<std::mutex> lock(mutex_);
    status_["packs"].push_back(verdict);
    writeStatus();
  }
  setEngineState("idle");
}

void HeadsetApp::scanRequests() {
  std::vector<fs::path> requests;
  for (const auto& entry : fs::directory_iterator(config_.localState / "requests"))
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      requests.push_back(entry.path());
  std::sort(requests.begin(), requests.end());
  for (const fs::path& request : requests) recordSession(request);
}

void HeadsetApp::recordSession(const fs::path& requestPath) {
  json request;
  try {
    std::ifstream in(requestPath);
    request = json::parse(in);
  } catch (const std::exception&) {
    request = json::object();  // an unreadable request fails below with its name
  }
  std::error_code ec;
  fs::remove(requestPath, ec);

  std::string name = sessionStamp();
  for (int n = 2;
       fs::exists(config_.localState / "sessions" / name) || fs::exists(config_.workFolder / name);
       ++n)
    name = sessionStamp() + "-" + std::to_string(n);
  json outcome = {
      {"name", name}, {"request", requestPath.filename().string()}, {"started", utcNow()}};
  const fs::path work = config_.workFolder / name;
  try {
    if (config_.sceneModel.isEmpty())
      throw Error(ErrorCode::InvalidArgument, requestPath.string(),
                  "scripted sessions need plumb-headset --scene MODEL");
    const bool walk = request.is_object() && request.contains("walk") &&
                      request["walk"].is_boolean() && request["walk"].get<bool>();
    if (!request.is_object() || (!request.contains("workspace") && !walk))
      throw Error(ErrorCode::FileUnreadable, requestPath.string(),
                  R"(a session request is JSON with a "workspace" number, or "walk": true)");
    json active;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      active = status_["activePack"];
    }
    if (!active.is_object())
      throw Error(ErrorCode::InvalidArgument, requestPath.string(), "no pack is active");
    const QString packPath =
        QString::fromStdString((config_.localState / "active" / active.value("file", "")).string());

    // The engine, as a device app calls it (plumb/plumb.h): the pack opened and verified
    // again, each frame fused as it arrives, the capture registered and logged.
    const OwnedPack pack = openPack(packPath.toStdString());
    setEngineState("capturing");
    SimulateRequest simulate;
    simulate.modelPath = config_.sceneModel;
    simulate.packPath = packPath;
    simulate.deviationsPath = config_.deviationsPath;
    simulate.outputFolder = QString::fromStdString(work.string());
    simulate.options.workspace = int(requestNumber(request, "workspace", 0, 0, 1e6, requestPath));
    simulate.options.seed = std::uint64_t(requestNumber(request, "seed", 1, 0, 1e15, requestPath));
    fs::create_directories(work);
    if (walk) {
      simulate.walkOptions.route.minLengthM =
          requestNumber(request, "walkLength", 20, 5, 1000, requestPath);
      simulate.walkOptions.route.minRooms =
          int(requestNumber(request, "walkRooms", 2, 1, 1000, requestPath));
      recordWalk(pack.get(), simulate, outcome);
    } else
      recordSweep(pack.get(), simulate, outcome);

    writeSessionManifest(work.string(), name, std::string("Plumb ") + PLUMB_VERSION_STRING);
    fs::rename(work, config_.localState / "sessions" / name);
    outcome["recorded"] = true;
    outcome["pack"] = active.value("sha256", "");
  } catch (const std::exception& e) {
    fs::remove_all(work, ec);
    outcome["recorded"] = false;
    outcome["error"] = said(e);
  }
  outcome["finished"] = utcNow();
  std::lock_guard<std::mutex> lock(mutex_);
  status_["lastSession"] = outcome;
  status_["engine"] = {{"state", "idle"}};
  writeStatus();
}

void HeadsetApp::recordSweep(PlumbPack pack, const SimulateRequest& simulate, json& outcome) {
  const SimulateOutcome captured = runSimulate(simulate, Progress{});
  const OwnedCapture capture = captureFor(captured.simulation.recording);
  outcome["captureGuidance"] = followCapture(captured.simulation.recording, capture.get());
  setEngineState("registering");
  const OwnedResult registered = registerCapture(pack, capture.get());
  logRegistration((fs::path(simulate.outputFolder.toStdString()) / kSessionLogName).string(),
                  registered.get());
  PlumbResultInfo info{};
  check(plumbResultGetInfo(registered.get(), &info));
  outcome["registration"] = statusName(info.status);
  outcome["workspace"] = info.workspace;
}

void HeadsetApp::recordWalk(PlumbPack pack, SimulateRequest simulate, json& outcome) {
  simulate.walk = true;
  WalkOptions& w = simulate.walkOptions;
  w.seed = simulate.options.seed;
  w.route.seed = simulate.options.seed;
  setEngineState("walking");
  runSimulate(simulate, Progress{});  // the walk's frames written to the recording folder
  // As on the device: each frame to the engine as it comes, the pose it gives shown at once
  // (status.json's engine.pose: where the holograms are drawn), every registration logged.
  const RecordingReader recording(simulate.outputFolder.toStdString());
  const OwnedWalk tracker = walkFor(pack, recording.lut(), recording.rig2cam());
  constexpr std::size_t kEveryFrames = 10;
  for (std::size_t k = 0; k < recording.frameCount(); ++k) {
    const DepthFrame frame = recording.frame(k);
    const PlumbDepthFrame f = cFrameOf(frame, k);
    PlumbWalkUpdate update{};
    check(plumbWalkAddDepthFrame(tracker.get(), &f, &update));
    if ((k + 1) % kEveryFrames != 0 && !update.registered) continue;
    json pose = nullptr;
    if (update.has_pose != 0)
      pose = std::vector<double>(update.bim_from_world, update.bim_from_world + 16);
    setEngine({{"state", "walking"},
               {"frames", k + 1},
               {"registrations", update.attempt_count},
               {"pose", pose}});
  }
  PlumbWalkSummary summary{};
  check(plumbWalkFinish(tracker.get(), &summary));
  OwnedSessionLog log;
  const std::string logPath =
      (fs::path(simulate.outputFolder.toStdString()) / kSessionLogName).string();
  check(plumbSessionLogOpen(logPath.c_str(), log.out()));
  for (std::size_t k = 0; k < summary.attempts; ++k)
    check(plumbSessionLogAppendWalkAttempt(log.get(), tracker.get(), k));
  outcome["registration"] = summary.accepted > 0 ? "walk registered" : "walk not registered";
  outcome["walk"] = {{"frames", summary.frames},
                     {"registrations", summary.attempts},
                     {"accepted", summary.accepted},
                     {"rooms", summary.rooms},
                     {"breaks", summary.breaks}};
}

std::string HeadsetApp::followCapture(const Recording& recording, PlumbCapture capture) {
  // As on the device, frames are fused as they arrive, and status.json tells the wearer what
  // is still missing every few frames.
  constexpr std::size_t kEveryFrames = 5;
  std::string guidance;
  for (std::size_t k = 0; k < recording.frames.size(); ++k) {
    const PlumbDepthFrame f = cFrameOf(recording.frames[k], k);
    check(plumbCaptureAddDepthFrame(capture, &f));
    if ((k + 1) % kEveryFrames != 0 && k + 1 != recording.frames.size()) continue;
    const char* text = nullptr;
    check(plumbCaptureGetGuidance(capture, &text));
    guidance = text;
    setEngine({{"state", "capturing"}, {"frames", k + 1}, {"guidance", guidance}});
  }
  return guidance;
}

void HeadsetApp::setEngineState(const std::string& state) {
  setEngine({{"state", state}});
}

void HeadsetApp::setEngine(nlohmann::json engine) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_["engine"] = std::move(engine);
  writeStatus();
}

std::string HeadsetApp::said(const std::exception& e) const {
  return withPathAs(withPathAs(message(e), config_.localState, "LocalState"), config_.workFolder,
                    "the recording folder");
}

void HeadsetApp::writeStatus() {
  json& packs = status_["packs"];
  while (packs.size() > kPackHistory) packs.erase(packs.begin());
  status_.erase("statusNotWritten");
  // Names that are not UTF-8 are written with replacement characters, never refused.
  const std::string text = status_.dump(1, ' ', false, json::error_handler_t::replace);
  try {
    writeFileAtomically((config_.localState / kStatusFileName).string(), text);
  } catch (const Error& e) {
    // A full disk: the last good status.json stays (it is replaced only whole), the app runs on
    // with this state in memory (status() says why it is not on disk), and writes it again at
    // the next change.
    status_["statusNotWritten"] = withPathAs(e.detail(), config_.localState, "LocalState");
  }
}

}  // namespace plumb::service
