// The link between the desktop and a headset, on loopback: plumb-headset serving the Device
// Portal, the desktop's client and command line, a proxy that cuts connections, attacks, and a
// client written from the public documentation (curl).

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <thread>

#include "TestSupport.h"
#include "app/HeadsetProcess.h"
#include "device/DeviceError.h"
#include "device/DeviceLink.h"
#include "headset/session/SessionLog.h"
#include "headset/session/SessionManifest.h"

namespace {

namespace fs = std::filesystem;
using plumb::device::DeviceError;
using plumb::device::DeviceProfile;
using plumb::device::PortalClient;

struct Result {
  int status = -1;
  std::string out, err;
};

Result run(const std::string& command, const plumb::test::TempDir& dir) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const int raw = std::system((command + " >" + out + " 2>" + err).c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, plumb::test::readFile(out),
          plumb::test::readFile(err)};
}

QJsonObject json(const std::string& text) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

// The folders a pull into `name` made beside it and left ("name.partial-XXXXXX").
std::vector<std::string> partialsOf(const plumb::test::TempDir& work, const std::string& name) {
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(work.path()))
    if (entry.path().filename().string().rfind(name + ".partial-", 0) == 0)
      left.push_back(entry.path().filename().string());
  return left;
}

// plumb-headset as a child process, with the desktop's profile of it.
class Headset : public plumb::test::HeadsetProcess {
 public:
  using HeadsetProcess::HeadsetProcess;
  DeviceProfile profile(int throughPort = 0) const {
    return {QStringLiteral("emulator"),
            QStringLiteral("https://127.0.0.1:%1").arg(throughPort ? throughPort : port),
            QStringLiteral("coordinator"), QString::fromStdString(fingerprint)};
  }
};

// A TCP proxy on loopback that cuts one connection once it has carried a given number of
// bytes in one direction (armed for one cut at a time).
class CuttingProxy {
 public:
  enum Direction { Upstream = 0, Downstream = 1 };

  explicit CuttingProxy(int target) : target_(target) {
    listener_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        listen(listener_, 64) != 0)
      ADD_FAILURE() << "the cutting proxy cannot listen on loopback";
    socklen_t size = sizeof address;
    getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &size);
    port_ = ntohs(address.sin_port);
    acceptor_ = std::thread([this] { acceptLoop(); });
  }
  ~CuttingProxy() {
    stopping_ = true;
    shutdown(listener_, SHUT_RDWR);
    close(listener_);
    acceptor_.join();
    for (std::thread& t : pumps_) t.join();
  }
  int port() const { return port_; }
  void arm(Direction direction, std::uint64_t afterBytes) {
    std::lock_guard<std::mutex> lock(mutex_);
    armed_ = true;
    direction_ = direction;
    after_ = afterBytes;
  }
  bool fired() {
    std::lock_guard<std::mutex> lock(mutex_);
    return !armed_;
  }

 private:
  void acceptLoop() {
    while (!stopping_) {
      const int client = accept(listener_, nullptr, nullptr);
      if (client < 0) return;
      const int server = socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in address{};
      address.sin_family = AF_INET;
      address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      address.sin_port = htons(std::uint16_t(target_));
      if (connect(server, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
        close(client);
        close(server);
        continue;
      }
      pumps_.emplace_back([this, client, server] { pump(client, server); });
    }
  }
  void pump(int client, int server) {
    std::uint64_t carried[2] = {0, 0};
    char buffer[16384];
    pollfd fds[2] = {{client, POLLIN, 0}, {server, POLLIN, 0}};
    while (!stopping_) {
      if (poll(fds, 2, 200) < 0) break;
      bool done = false;
      for (int side = 0; side < 2 && !done; ++side) {
        if (!(fds[side].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        const ssize_t n = read(fds[side].fd, buffer, sizeof buffer);
        if (n <= 0) {
          done = true;
          break;
        }
        auto send = std::size_t(n);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          // side 0 reads from the client: bytes going upstream.
          if (armed_ && direction_ == side && carried[side] + send >= after_) {
            send = std::size_t(after_ - std::min(after_, carried[side]));
            armed_ = false;
            done = true;
          }
        }
        if (send > 0 && write(fds[1 - side].fd, buffer, send) != ssize_t(send)) done = true;
        carried[side] += send;
      }
      if (done) break;
    }
    close(client);
    close(server);
  }

  int target_;
  int listener_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::thread acceptor_;
  std::vector<std::thread> pumps_;
  std::mutex mutex_;
  bool armed_ = false;
  int direction_ = 0;
  std::uint64_t after_ = 0;
};

// Every file under a folder with its size and modification time: what a request may not change.
std::map<std::string, std::string> tree(const fs::path& folder) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const std::string stamp =
        entry.is_directory()
            ? "folder"
            : std::to_string(entry.file_size()) + "@" +
                  std::to_string(entry.last_write_time().time_since_epoch().count());
    out[fs::relative(entry.path(), folder).string()] = stamp;
  }
  return out;
}

std::string curlStatus(const std::string& arguments, const plumb::test::TempDir& dir) {
  return run("curl -sk -o /dev/null -w '%{http_code}' " + arguments, dir).out;
}

class DeviceLink : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    static int argc = 1;
    static char name[] = "device_link_test";
    static char* argv[] = {name, nullptr};
    if (!QCoreApplication::instance()) new QCoreApplication(argc, argv);
    siteDir = new plumb::test::TempDir;
    const std::string cli = PLUMB_CLI;
    ASSERT_EQ(
        run(cli + " synth lab --rooms 4 --seed 3 -o " + siteDir->file("site"), *siteDir).status, 0);
    for (const char* seed : {"1", "2"}) {
      const Result prep =
          run(cli + " prepare " + siteDir->file("site/model.glb") + " -q -o " +
                  siteDir->file(std::string("site-") + seed + ".plumbpack") + " --seed " + seed,
              *siteDir);
      ASSERT_EQ(prep.status, 0) << prep.err;
    }
  }
  static void TearDownTestSuite() { delete siteDir; }
  static std::string pack(int i) {
    return siteDir->file("site-" + std::to_string(i) + ".plumbpack");
  }
  static QString qpack(int i) { return QString::fromStdString(pack(i)); }
  static plumb::test::TempDir* siteDir;
};
plumb::test::TempDir* DeviceLink::siteDir = nullptr;

PortalClient client(const DeviceProfile& profile, const char* password = "s3cret") {
  return {profile, QString::fromLatin1(password), nullptr};
}

TEST_F(DeviceLink, RoundTripFromPackToReviewThroughTheCommandLine) {
  const plumb::test::TempDir work;
  Headset headset(work.path() / "device", {"--scene", siteDir->file("site/model.glb")});
  ASSERT_GT(headset.port, 0);
  const std::string env =
      "PLUMB_CONFIG_DIR=" + work.file("config") + " PLUMB_DEVICE_PASSWORD=s3cret ";
  // setsid: no controlling terminal, so that the CLI's questions (trust, password) are never
  // asked of whoever runs the tests; it must then refuse or use the environment.
  const std::string cli = env + "setsid -w " + PLUMB_CLI;

  Result r = run(cli + " device add hl2 --url " + headset.url() + " --user coordinator", work);
  EXPECT_NE(r.status, 0) << "an unknown certificate is not trusted without being asked";
  EXPECT_NE(r.err.find("not trusted"), std::string::npos) << r.err;
  r = run(
      cli + " device add hl2 --url " + headset.url() + " --user coordinator --trust-on-first-use",
      work);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run(cli + " device list --json", work);
  const QJsonObject device = json(r.out).value("devices").toArray().at(0).toObject();
  EXPECT_EQ(device.value("certificateSha256").toString().toStdString(), headset.fingerprint);
  EXPECT_EQ(plumb::test::readFile(work.file("config/devices.json")).find("s3cret"),
            std::string::npos)
      << "the password is never written";

  r = run(cli + " push " + pack(1) + " --device hl2 --json -q", work);
  ASSERT_EQ(r.status, 0) << r.err;
  const QJsonObject pushed = json(r.out);
  EXPECT_EQ(pushed.value("sha256").toString().toStdString(), plumb::sha256OfFile(pack(1)));

  r = run(cli + " record --device hl2 --workspace 1 --seed 1 --json", work);
  ASSERT_EQ(r.status, 0) << r.err;
  const QJsonObject recorded = json(r.out);
  EXPECT_EQ(recorded.value("registration").toString().toStdString(), "registered");
  // What the capture still missed when it stopped (live guidance's last words; a whole turn).
  EXPECT_TRUE(recorded.value("captureGuidance").isString()) << r.out;
  const std::string session = recorded.value("name").toString().toStdString();

  r = run(cli + " sessions --device hl2 --json", work);
  ASSERT_EQ(r.status, 0) << r.err;
  const QJsonArray sessions = json(r.out).value("sessions").toArray();
  ASSERT_EQ(sessions.size(), 1);
  EXPECT_EQ(sessions.at(0).toObject().value("name").toString().toStdString(), session);
  EXPECT_TRUE(sessions.at(0).toObject().value("complete").toBool());
  EXPECT_EQ(sessions.at(0).toObject().value("registration").toString().toStdString(), "registered");
  EXPECT_FALSE(sessions.at(0).toObject().value("room").toString().isEmpty());
  EXPECT_GT(sessions.at(0).toObject().value("fitness").toDouble(), 0.3);
  EXPECT_FALSE(sessions.at(0).toObject().value("started").toString().isEmpty());

  // A link where an older Plumb put its partial pull, into a folder of the user's: a pull
  // neither empties nor writes through it (it uses a new folder of its own).
  fs::create_directories(work.file("victim"));
  std::ofstream(work.file("victim/keep.txt")) << "the user's";
  fs::create_directory_symlink(work.file("victim"), work.file("pulled.partial"));
  r = run(cli + " pull " + session + " --device hl2 -o " + work.file("pulled") + " --json -q",
          work);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(json(r.out).value("verified").toBool());
  EXPECT_TRUE(fs::exists(work.file("pulled/plumb-session.log")));
  EXPECT_EQ(plumb::test::readFile(work.file("victim/keep.txt")), "the user's");
  EXPECT_EQ(std::distance(fs::directory_iterator(work.file("victim")), fs::directory_iterator()),
            1);
  EXPECT_TRUE(partialsOf(work, "pulled").empty());
  r = run(cli + " pull " + session + " --device hl2 -o " + work.file("pulled") + " -q", work);
  EXPECT_NE(r.status, 0) << "a pull never writes into a folder that holds data";

  r = run(cli + " review --pack " + pack(1) + " --model " + siteDir->file("site/model.glb") +
              " --session " + work.file("pulled") + " --json -q",
          work);
  ASSERT_EQ(r.status, 0) << r.err;
  const QJsonObject review = json(r.out);
  EXPECT_EQ(review.value("registration").toObject().value("workspace").toInt(), 1)
      << r.out.substr(0, 400);
  EXPECT_GT(review.value("elements").toArray().size(), 3);

  r = run(cli + " sessions --device hl2 --delete " + session, work);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_empty(headset.localState / "sessions"));
}

// A scripted walk on the emulated headset: its frames go to the engine (through the C API) as
// they come, every registration is in the session's log, and the walk's figures come back.
TEST_F(DeviceLink, AScriptedWalkIsRegisteredAsItIsWalked) {
  const plumb::test::TempDir work;
  Headset headset(work.path() / "device", {"--scene", siteDir->file("site/model.glb")});
  ASSERT_GT(headset.port, 0);
  PortalClient direct = client(headset.profile());
  ASSERT_NO_THROW(plumb::device::pushPack(direct, qpack(1), {}, {}));
  const QJsonObject walked = plumb::device::recordScriptedWalk(direct, 15, 2);
  EXPECT_TRUE(walked.value("recorded").toBool());
  const QJsonObject w = walked.value("walk").toObject();
  EXPECT_GT(w.value("frames").toInt(), 30);
  EXPECT_GE(w.value("registrations").toInt(), 2);
  EXPECT_GE(w.value("accepted").toInt(), 1) << QJsonDocument(walked).toJson().toStdString();
  const fs::path session =
      headset.localState / "sessions" / walked.value("name").toString().toStdString();
  const plumb::SessionLog log = plumb::readSessionLog((session / "plumb-session.log").string());
  int walkRecords = 0;
  for (const nlohmann::json& record : log.records)
    walkRecords += record.value("type", "") == "walk registration" ? 1 : 0;
  EXPECT_EQ(walkRecords, w.value("registrations").toInt());
  EXPECT_TRUE(fs::exists(session / "truth.json"));

  // A request whose walk length is not a number is refused, naming the field.
  direct.uploadBytes(QString::fromLatin1(plumb::device::kRequestsFolder), "bad-walk.json",
                     R"({"walk": true, "walkLength": "far"})");
  for (int k = 0; k < 200; ++k) {
    const QJsonObject last = plumb::device::headsetStatus(direct).value("lastSession").toObject();
    if (last.value("request").toString() == "bad-walk.json") {
      EXPECT_FALSE(last.value("recorded").toBool());
      EXPECT_NE(last.value("error").toString().toStdString().find("\"walkLength\" is a number"),
                std::string::npos)
          << last.value("error").toString().toStdString();
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ADD_FAILURE() << "the bad request was never answered";
}

TEST_F(DeviceLink, CutTransfersNeverLeaveACorruptPackActive) {
  const plumb::test::TempDir work;
  Headset headset(work.path() / "device", {"--scene", siteDir->file("site/model.glb")});
  ASSERT_GT(headset.port, 0);
  PortalClient direct = client(headset.profile());
  plumb::device::LinkOptions options;
  options.retryDelaySeconds = 0.02;
  ASSERT_NO_THROW(plumb::device::pushPack(direct, qpack(1), {}, options));
  const QString session =
      plumb::device::recordScriptedSession(direct, 1, 3).value("name").toString();
  const std::uint64_t packBytes = fs::file_size(pack(1));
  const std::uint64_t sessionBytes = plumb::device::listSessions(direct).at(0).bytes;

  CuttingProxy proxy(headset.port);
  PortalClient cut = client(headset.profile(proxy.port()));
  std::mt19937_64 random(20261216);
  const std::string sha[2] = {plumb::sha256OfFile(pack(1)), plumb::sha256OfFile(pack(2))};
  int verified = 0, failedClearly = 0, cutsFired = 0;
  for (int i = 0; i < 200; ++i) {
    options.retries = i % 5 == 0 ? 0 : 4;  // some transfers must fail, and say so
    const bool push = i % 2 == 0;
    const std::uint64_t after =
        std::uniform_int_distribution<std::uint64_t>(0, push ? packBytes : sessionBytes)(random);
    proxy.arm(push ? CuttingProxy::Upstream : CuttingProxy::Downstream, after);
    const int which = (i / 2) % 2;
    bool pushVerified = false;
    try {
      if (push) {
        plumb::device::pushPack(cut, qpack(which + 1), {}, options);
        pushVerified = true;
      } else {
        const std::string folder = work.file("pull-" + std::to_string(i));
        plumb::device::pullSession(cut, session, QString::fromStdString(folder), {}, options);
        // Verified against the manifest; checked again here, file by file.
        const plumb::SessionManifest manifest = plumb::parseSessionManifest(
            plumb::test::readFile(fs::path(folder) / plumb::kSessionManifestName), folder);
        for (const auto& f : manifest.files) {
          ASSERT_EQ(plumb::sha256OfFile(folder + "/" + f.name), f.sha256) << f.name;
        }
        fs::remove_all(folder);
      }
      ++verified;
    } catch (const DeviceError& e) {
      ++failedClearly;
      EXPECT_NE(e.message().indexOf("emulator"), -1) << "the error names the device: " << e.what();
      EXPECT_FALSE(fs::exists(work.file("pull-" + std::to_string(i)))) << "no half-pulled session";
      EXPECT_TRUE(partialsOf(work, "pull-" + std::to_string(i)).empty());
    }
    cutsFired += proxy.fired();
    // Whatever happened, the headset's active pack is a whole, verified one.
    const QJsonObject status = plumb::device::headsetStatus(direct);
    const QJsonObject activePack = status.value("activePack").toObject();
    const std::string activeSha = activePack.value("sha256").toString().toStdString();
    ASSERT_TRUE(activeSha == sha[0] || activeSha == sha[1]) << activeSha;
    ASSERT_EQ(plumb::sha256OfFile((headset.localState / "active" /
                                   activePack.value("file").toString().toStdString())
                                      .string()),
              activeSha);
    if (push && pushVerified) {
      EXPECT_EQ(activeSha, sha[which]) << "a verified push left another pack active";
    }
  }
  std::printf("200 transfers through the cutting proxy: %d verified, %d clear errors, %d cut\n",
              verified, failedClearly, cutsFired);
  EXPECT_GT(cutsFired, 150);
  EXPECT_GT(verified, 100);
  EXPECT_GT(failedClearly, 0);
  for (const auto& entry : fs::directory_iterator(headset.localState / "packs"))
    EXPECT_EQ(entry.path().extension(), ".plumbpack")
        << "a partial upload is visible: " << entry.path();
}

TEST_F(DeviceLink, HeadsetRefusesACorruptPackAndKeepsThePreviousOne) {
  const plumb::test::TempDir work;
  Headset headset(work.path() / "device");
  PortalClient direct = client(headset.profile());
  plumb::device::pushPack(direct, qpack(1), {});
  std::string bytes = plumb::test::readFile(pack(2));
  bytes[bytes.size() / 2] ^= 0x40;
  direct.uploadBytes(plumb::device::kPacksFolder, "broken.plumbpack",
                     QByteArray::fromStdString(bytes));
  QJsonObject status;
  ASSERT_TRUE(plumb::test::eventually([&] {  // the headset has judged the upload
    status = plumb::device::headsetStatus(direct);
    const QJsonArray packs = status.value("packs").toArray();
    return packs.last().toObject().value("file").toString() == "broken.plumbpack";
  }));
  const QJsonObject verdict = status.value("packs").toArray().last().toObject();
  EXPECT_EQ(verdict.value("verdict").toString().toStdString(), "refused");
  EXPECT_FALSE(verdict.value("reason").toString().isEmpty());
  EXPECT_EQ(status.value("activePack").toObject().value("sha256").toString().toStdString(),
            plumb::sha256OfFile(pack(1)));
  // A damaged pack is not even sent.
  std::ofstream(work.file("damaged.plumbpack"), std::ios::binary) << bytes;
  EXPECT_THROW(
      plumb::device::pushPack(direct, QString::fromStdString(work.file("damaged.plumbpack")), {}),
      plumb::Error);
}

TEST_F(DeviceLink, CancelledPushStopsAndLeavesThePreviousPackActive) {
  const plumb::test::TempDir work;
  Headset headset(work.path() / "device");
  PortalClient direct = client(headset.profile());
  plumb::device::pushPack(direct, qpack(1), {});
  std::atomic<bool> cancel{false};
  double reported = 0;
  plumb::Progress progress;
  progress.cancel = &cancel;
  progress.report = [&](const std::string& stage, double fraction) {
    if (stage.find("uploading") != std::string::npos && fraction > 0.2) cancel = true;
    reported = std::max(reported, fraction);
  };
  try {
    plumb::device::pushPack(direct, qpack(2), progress);
    ADD_FAILURE() << "the push was not cancelled";
  } catch (const DeviceError& e) {
    EXPECT_EQ(e.kind(), DeviceError::Kind::Cancelled) << e.what();
  }
  EXPECT_GT(reported, 0.2);
  // The headset has dropped the cut upload once its temporary file is gone.
  const fs::path uploads = work.path() / "device" / "DevicePortal" / "uploads";
  ASSERT_TRUE(plumb::test::eventually([&] { return fs::is_empty(uploads); }));
  EXPECT_EQ(plumb::device::headsetStatus(direct)
                .value("activePack")
                .toObject()
                .value("sha256")
                .toString()
                .toStdString(),
            plumb::sha256OfFile(pack(1)));
  EXPECT_FALSE(fs::exists(headset.localState / "packs" / "site-2.plumbpack"));
  EXPECT_FALSE(fs::exists(headset.localState / "packs" / "site-2.plumbpack.uploading"));
}

TEST_F(DeviceLink, AttacksAreAnsweredWithTheRightStatusAndWriteNothing) {
  const plumb::test::TempDir work;
  Headset headset(work.path() / "device", {"--quota-mb", "1"});
  Headset other(work.path() / "other");
  ASSERT_GT(headset.port, 0);
  ASSERT_GT(other.port, 0);
  const std::string pfn = "Plumb.Headset_" PLUMB_VERSION_STRING ".0_arm64__p1umbh0l0s2e7";
  const std::string files =
      headset.url() + "/api/filesystem/apps/file?knownfolderid=LocalAppData&packagefullname=" + pfn;
  const std::string auth = " -u coordinator:s3cret ";
  std::ofstream(work.file("payload.bin")) << "payload";
  // A valid CSRF token for this server, and one for another.
  run("curl -sk" + auth + "-c " + work.file("jar") + " " + headset.url() +
          "/api/filesystem/apps/knownfolders",
      work);
  run("curl -sk" + auth + "-c " + work.file("other-jar") + " " + other.url() +
          "/api/filesystem/apps/knownfolders",
      work);
  auto token = [&](const std::string& jar) {
    std::ifstream in(work.file(jar));
    std::string line, last;
    while (std::getline(in, line))
      if (line.find("CSRF-Token") != std::string::npos) last = line.substr(line.rfind('\t') + 1);
    return last;
  };
  const std::string good = token("jar"), stale = token("other-jar");
  ASSERT_EQ(good.size(), 64u);
  ASSERT_EQ(stale.size(), 64u);
  const std::string csrf = " -b " + work.file("jar") + " -H 'X-CSRF-Token: " + good + "' ";
  const std::map<std::string, std::string> before = tree(headset.localState);
  const fs::path outside = work.path() / "outside";
  fs::create_directories(outside);
  fs::create_directory_symlink(outside, headset.localState / "packs" / "link");

  const std::string upload = "-F 'file=@" + work.file("payload.bin") + "' '" + files;
  // Credentials.
  EXPECT_EQ(curlStatus(headset.url() + "/api/app/packagemanager/packages", work), "401");
  EXPECT_EQ(curlStatus("-u coordinator:wrong " + headset.url() + "/api/app/packagemanager/packages",
                       work),
            "401");
  EXPECT_EQ(curlStatus("-u coordinator:wrong " + csrf + upload +
                           "&path=%5CLocalState%5Cpacks&extract=false'",
                       work),
            "401");
  // A third failure opens a back-off window: the next attempt, even with the right password,
  // is answered at once with 429 and Retry-After (no worker waits), and once the window has
  // passed the owner gets in.
  const std::string packages = headset.url() + "/api/app/packagemanager/packages";
  EXPECT_EQ(curlStatus("-u coordinator:guess " + packages, work), "401");
  EXPECT_EQ(curlStatus(auth + packages, work), "429");
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // Retry-After: 1
  EXPECT_EQ(curlStatus(auth + packages, work), "200");
  // CSRF: missing, stale (another device's), forged (cookie and header agree but never issued).
  EXPECT_EQ(curlStatus(auth + upload + "&path=%5CLocalState%5Cpacks&extract=false'", work), "403");
  EXPECT_EQ(curlStatus(auth + "-b CSRF-Token=" + stale + " -H 'X-CSRF-Token: " + stale + "' " +
                           upload + "&path=%5CLocalState%5Cpacks&extract=false'",
                       work),
            "403");
  const std::string forged(64, 'a');
  EXPECT_EQ(curlStatus(auth + "-b CSRF-Token=" + forged + " -H 'X-CSRF-Token: " + forged +
                           "' -X DELETE '" + files + "&path=%5CLocalState&filename=status.json'",
                       work),
            "403");
  // Path traversal in `path` and in `filename` (query and multipart).
  for (const char* path :
       {"%5CLocalState%5C..%5C..%5C..", "..%5C..", "C:%5CWindows", "%5C%5Cserver%5Cshare",
        "%5CLocalState%5Cpacks%5Clink", "%2Fetc", "%5CLocalState%5CCON"}) {
    EXPECT_EQ(curlStatus(auth + csrf + upload + "&path=" + path + "&extract=false'", work), "403")
        << path;
    EXPECT_EQ(
        curlStatus(auth + "'" + headset.url() +
                       "/api/filesystem/apps/files?knownfolderid=LocalAppData&packagefullname=" +
                       pfn + "&path=" + path + "'",
                   work),
        "403")
        << path;
  }
  for (const char* name :
       {"..%5C..%5Cevil", "..%2F..%2Fevil", "%2Fetc%2Fpasswd", "NUL", "x%3Astream", "link"}) {
    EXPECT_EQ(
        curlStatus(auth + "'" + files + "&path=%5CLocalState%5Cpacks&filename=" + name + "'", work),
        "403")
        << name;
    EXPECT_EQ(curlStatus(auth + csrf + "-X DELETE '" + files +
                             "&path=%5CLocalState%5Cpacks&filename=" + name + "'",
                         work),
              "403")
        << name;
  }
  for (const char* name : {"../../evil", R"(..\\..\\evil)", "/tmp/evil", "CON"})
    EXPECT_EQ(curlStatus(auth + csrf + "-F 'file=@" + work.file("payload.bin") + ";filename=" +
                             name + "' '" + files + "&path=%5CLocalState%5Cpacks&extract=false'",
                         work),
              "403")
        << name;
  EXPECT_EQ(
      curlStatus(
          auth + csrf + "-X POST '" + headset.url() +
              "/api/filesystem/apps/rename?knownfolderid=LocalAppData&packagefullname=" + pfn +
              "&path=%5CLocalState&filename=status.json&newfilename=..%5C..%5Cstatus.json'",
          work),
      "403");
  // Oversized uploads beyond the quota (1 MB here), with and without a declared length.
  std::ofstream(work.file("big.bin")) << std::string(3 << 20, 'x');
  EXPECT_EQ(curlStatus(auth + csrf + "-F 'file=@" + work.file("big.bin") + "' '" + files +
                           "&path=%5CLocalState%5Cpacks&extract=false'",
                       work),
            "413");
  EXPECT_EQ(
      curlStatus(auth + csrf + "-H 'Transfer-Encoding: chunked' -F 'file=@" + work.file("big.bin") +
                     "' '" + files + "&path=%5CLocalState%5Cpacks&extract=false'",
                 work),
      "413");
  // Uploads do not create folders.
  EXPECT_EQ(
      curlStatus(auth + csrf + upload + "&path=%5CLocalState%5Cnew-folder&extract=false'", work),
      "404");
  EXPECT_FALSE(fs::exists(headset.localState / "new-folder"));
  // No extraction flag: the device's own answer.
  EXPECT_EQ(curlStatus(auth + csrf + upload + "&path=%5CLocalState%5Cpacks'", work), "400");

  fs::remove(headset.localState / "packs" / "link");
  EXPECT_EQ(tree(headset.localState), before) << "an attack wrote into LocalState";
  EXPECT_TRUE(fs::is_empty(outside));
  EXPECT_TRUE(fs::is_empty(work.path() / "device" / "DevicePortal" / "uploads"));

  // A device that presents another certificate than the pinned one: refused before anything
  // is sent (the other device's LocalState is untouched).
  DeviceProfile pinned = headset.profile();
  pinned.url = QString::fromStdString(other.url());
  const auto otherBefore = tree(other.localState);
  PortalClient impostor = client(pinned);
  try {
    plumb::device::pushPack(impostor, qpack(1), {});
    ADD_FAILURE() << "a changed certificate was accepted";
  } catch (const DeviceError& e) {
    EXPECT_EQ(e.kind(), DeviceError::Kind::CertificateChanged);
    EXPECT_NE(e.message().indexOf("has changed"), -1) << e.what();
  }
  EXPECT_EQ(tree(other.localState), otherBefore);
  // And a wrong password is a clear error, not a retry loop.
  PortalClient wrong = client(headset.profile(), "nope");
  try {
    plumb::device::listSessions(wrong);
    ADD_FAILURE() << "a wrong password was accepted";
  } catch (const DeviceError& e) {
    EXPECT_EQ(e.kind(), DeviceError::Kind::Unauthorized);
  }
}

TEST_F(DeviceLink, ClientWrittenFromThePublicDocumentationWorksUnchanged) {
  const plumb::test::TempDir work;
  Headset headset(work.path() / "device");
  ASSERT_GT(headset.port, 0);
  const std::string script = std::string(PLUMB_SOURCE_DIR) + "/tests/app/device/wdp_curl_client.sh";
  for (const std::string& url :
       {headset.url(), "http://127.0.0.1:" + std::to_string(headset.httpPort)}) {
    const Result r = run("bash " + script + " " + url + " coordinator s3cret " +
                             work.file("curl-" + std::to_string(url.size())),
                         work);
    EXPECT_EQ(r.status, 0) << url << "\n" << r.out << r.err;
    EXPECT_NE(r.out.find("all WDP calls behaved as documented"), std::string::npos) << r.out;
  }
  EXPECT_TRUE(fs::is_empty(headset.localState / "requests"));
}

}  // namespace
