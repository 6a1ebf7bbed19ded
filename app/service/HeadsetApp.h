#pragma once
// What the Plumb app does on the headset, around its engine, as plumb-headset emulates it:
//   - a pack uploaded into LocalState\packs is validated (format, version, content hash) and
//     activated atomically: the app keeps its own verified copy in LocalState\active, and only
//     then does status.json name it. A partial, interrupted or corrupt upload is never used and
//     the previous pack stays active.
//   - LocalState\status.json says which pack is active (and its hash), the last session, the
//     engine's state and the packs it refused.
//   - in emulator mode, a request file in LocalState\requests runs a scripted session: stand in
//     a room of the as-built scene (the simulator), capture the sweep, register it with the
//     active pack, and record it to LocalState\sessions\<YYYY-MM-DD-HHMMSS>\ in StreamRecorder
//     layout with Plumb's log and a manifest of every file's size and SHA-256. The session is
//     recorded elsewhere and moved in whole. While it captures, the frames are fused as they
//     arrive and status.json says what is still missing (engine.guidance: live guidance).
//     A walk request ("walk": true) records a walk through the scene's rooms instead, each
//     frame given to the engine as it comes and the pose it shows in status.json
//     (engine.pose), as holograms follow the corrections while the wearer walks.
// The work runs on one worker thread; the Device Portal only tells it which folder changed.

#include <QString>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include <plumb/plumb.h>

namespace plumb {
struct Recording;
struct SimulateRequest;
}  // namespace plumb

namespace plumb::service {

constexpr const char* kStatusFileName = "status.json";
constexpr const char* kPackUploadSuffix = ".uploading";  ///< Names the app ignores in packs.

struct HeadsetAppConfig {
  std::filesystem::path localState;  ///< The app's LocalState folder.
  std::filesystem::path workFolder;  ///< Sessions being recorded (outside LocalState).
  QString sceneModel;                ///< The as-built scene's model; empty: no scripted sessions.
  QString deviationsPath;            ///< The as-built's deviation spec (optional).
};

class HeadsetApp {
 public:
  explicit HeadsetApp(HeadsetAppConfig config);
  ~HeadsetApp();
  HeadsetApp(const HeadsetApp&) = delete;
  HeadsetApp& operator=(const HeadsetApp&) = delete;

  /// Something was written into `folder`; the worker looks at it soon. Thread-safe.
  void filesChanged(const std::filesystem::path& folder);
  /// Waits until every change told so far has been handled (for tests and shutdown).
  void waitUntilIdle();
  /// The status as status.json holds it.
  nlohmann::json status() const;

 private:
  void run();
  void scanPacks();
  void scanRequests();
  void activate(const std::filesystem::path& upload);
  void recordSession(const std::filesystem::path& request);
  /// Fuses the capture frame by frame as the device does, telling status.json every few frames
  /// what is still missing (engine.guidance); returns what is missing at the end.
  std::string followCapture(const Recording& recording, PlumbCapture capture);
  /// A sweep in the request's room, fused as it comes, registered and logged.
  void recordSweep(PlumbPack pack, const SimulateRequest& simulate, nlohmann::json& outcome);
  /// A walk ("walk": true, "walkLength" metres, "walkRooms" in `simulate`'s walk options),
  /// registered frame by frame as it is walked, the live pose in status.json, every
  /// registration logged.
  void recordWalk(PlumbPack pack, SimulateRequest simulate, nlohmann::json& outcome);
  void setEngineState(const std::string& state);
  /// status.json's engine record, written at once.
  void setEngine(nlohmann::json engine);
  void writeStatus();  // with mutex_ held
  /// What status.json says of `e`: its message, with device paths relative to LocalState.
  std::string said(const std::exception& e) const;

  HeadsetAppConfig config_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<std::filesystem::path> queue_;
  bool busy_ = false;
  bool stopping_ = false;
  nlohmann::json status_;  ///< With "statusNotWritten" (why) while the disk refuses status.json.
  std::map<std::string, std::string> seenPacks_;  ///< Upload name -> size and time looked at.
  std::thread worker_;
};

}  // namespace plumb::service
