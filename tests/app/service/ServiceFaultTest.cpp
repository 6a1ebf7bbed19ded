// The headset service under faults and abuse (ctest -L fault): it never aborts, and it starts
// again on the same storage after each trigger. File names that are not UTF-8, a forged or
// damaged status.json, a full disk (a small tmpfs in this test's private mount namespace), the
// app's own files written through the portal, cross-site requests on the plain HTTP port, and
// uploads without a length. Each case fails on the service as it was before its fix.

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "TestSupport.h"
#include "app/HeadsetProcess.h"
#include "app/service/RawHttp.h"
#include "engine/desktop/SamplePack.h"
#include "headset/session/SessionManifest.h"

// After Eigen: httplib brings <resolv.h>, whose _res macro breaks Eigen's headers. (Its
// pkg-config flags turn TLS on, for the clients of the HTTPS port.)
#include <httplib.h>

namespace plumb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::HeadsetProcess;
using test::kCredentials;
using test::openConnection;
using test::received;
using test::sendByHand;

std::string percentEncoded(const std::string& text) {
  static const char* digits = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.') {
      out += char(c);
    } else {
      out += '%';
      out += digits[c >> 4];
      out += digits[c & 15];
    }
  }
  return out;
}

// A Device Portal client on the plain HTTP port, as a script would be.
class Portal {
 public:
  explicit Portal(int port) : client_("127.0.0.1", port) {
    client_.set_basic_auth("coordinator", "s3cret");
    client_.set_read_timeout(20, 0);
    const auto packages = client_.Get("/api/app/packagemanager/packages");
    if (packages && packages->status == 200)
      package_ = json::parse(packages->body)["InstalledPackages"][0]["PackageFullName"];
  }
  bool answers() {
    const auto r = client_.Get("/api/app/packagemanager/packages");
    return r && r->status == 200;
  }
  std::string query(const std::string& folder, const std::string& more = {}) const {
    return "?knownfolderid=LocalAppData&packagefullname=" + percentEncoded(package_) +
           "&path=" + percentEncoded(folder) + more;
  }
  /// Uploads `bytes` as `name` into `folder` ("\LocalState\packs"); the status, or -1.
  int upload(const std::string& folder, const std::string& name, const std::string& bytes,
             const httplib::Headers& headers = {}) {
    const httplib::MultipartFormDataItems items = {
        {"file", bytes, name, "application/octet-stream"}};
    const auto r = client_.Post(
        ("/api/filesystem/apps/file" + query(folder, "&extract=false")).c_str(), headers, items);
    last_ = r ? r->body : std::string();
    return r ? r->status : -1;
  }
  int rename(const std::string& folder, const std::string& from, const std::string& to) {
    const auto r = client_.Post(("/api/filesystem/apps/rename" + query(folder) + "&filename=" +
                                 percentEncoded(from) + "&newfilename=" + percentEncoded(to))
                                    .c_str());
    return r ? r->status : -1;
  }
  int remove(const std::string& folder, const std::string& name) {
    const auto r = client_.Delete(
        ("/api/filesystem/apps/file" + query(folder) + "&filename=" + percentEncoded(name))
            .c_str());
    return r ? r->status : -1;
  }
  httplib::Client& raw() { return client_; }
  const std::string& lastBody() const { return last_; }

 private:
  httplib::Client client_;
  std::string package_, last_;
};

json statusOn(const fs::path& localState) {
  std::ifstream in(localState / "status.json");
  return json::parse(in, nullptr, false);
}

// Waits until the app's status says `done` (at most 20 s); the status then.
json statusWhen(const fs::path& localState, const std::function<bool(const json&)>& done) {
  json status;
  for (int i = 0; i < 400; ++i) {
    status = statusOn(localState);
    if (!status.is_discarded() && done(status)) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return status;
}

// The verdict status.json gives the upload `name` (waiting for it), or "" when none comes.
std::string verdictOn(const fs::path& localState, const std::string& name) {
  const json status = statusWhen(localState, [&](const json& s) {
    return std::any_of(s["packs"].begin(), s["packs"].end(),
                       [&](const json& p) { return p.value("file", "") == name; });
  });
  if (status.is_discarded()) return {};
  for (const json& p : status["packs"])
    if (p.value("file", "") == name) return p.value("verdict", "");
  return {};
}

// Starts the service on `root` and waits until it answers.
std::unique_ptr<HeadsetProcess> started(const fs::path& root) {
  auto headset = std::make_unique<HeadsetProcess>(root);
  EXPECT_TRUE(headset->alive()) << "the service did not start: " << headset->ending();
  EXPECT_GT(headset->httpPort, 0);
  return headset;
}

// The service answers, and starts again on the same storage and answers again.
void expectUpAndRestarts(std::unique_ptr<HeadsetProcess>& headset, const fs::path& root,
                         const std::string& after) {
  ASSERT_TRUE(headset->alive()) << "after " << after << ", it ended: " << headset->ending();
  EXPECT_TRUE(Portal(headset->httpPort).answers()) << "after " << after;
  headset.reset();
  headset = started(root);
  ASSERT_TRUE(headset->alive()) << "restarted after " << after << ": " << headset->ending();
  EXPECT_TRUE(Portal(headset->httpPort).answers()) << "restarted after " << after;
}

TEST(ServiceFaults, NamesThatAreNotUtf8AreRefusedAndNeverAbortIt) {
  test::TempDir dir;
  const fs::path root = dir.file("device");
  auto headset = started(root);
  Portal portal(headset->httpPort);
  const std::string bad = "\xff\xfe-pack.plumbpack";
  EXPECT_EQ(portal.upload("\\LocalState\\packs", bad, "x"), 400) << portal.lastBody();
  // Nor in a query parameter: 400, and no exception text in the answer.
  const auto r =
      portal.raw().Get(("/api/filesystem/apps/files" + portal.query("\\LocalState\\\xff")).c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_FALSE(r->has_header("EXCEPTION_WHAT"));
  // Nor in the method (found by fuzz_portal_request: the refusal quoting it threw, 500).
  const std::string odd = sendByHand(headset->httpPort,
                                     "POST\xff\xfe /api/x HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                     "Authorization: Basic " +
                                         std::string(kCredentials) + "\r\n\r\n");
  EXPECT_EQ(odd.substr(0, 12), "HTTP/1.1 404") << odd.substr(0, 200);
  ASSERT_NO_FATAL_FAILURE(expectUpAndRestarts(headset, root, "a name that is not UTF-8"));
  // Such a name left in packs/ by other means: the app records it (replacement characters)
  // and stays up, now and at every start.
  std::ofstream(headset->localState / "packs" / bad) << "not a pack";
  ASSERT_NO_FATAL_FAILURE(
      expectUpAndRestarts(headset, root, "a pack named in bytes that are not UTF-8"));
  const json status =
      statusWhen(headset->localState, [](const json& s) { return !s["packs"].empty(); });
  ASSERT_FALSE(status.is_discarded());
  ASSERT_FALSE(status["packs"].empty());
  EXPECT_EQ(status["packs"].back()["verdict"], "refused");
}

TEST(ServiceFaults, ADamagedStatusIsSetAsideAndRebuiltFromDisk) {
  test::TempDir dir;
  const fs::path root = dir.file("device");
  auto headset = started(root);
  const std::string pack = bytesOf(samplePack());
  ASSERT_EQ(Portal(headset->httpPort).upload("\\LocalState\\packs", "site.plumbpack", pack), 200);
  const json active = statusWhen(
      headset->localState, [](const json& s) { return s["activePack"].is_object(); })["activePack"];
  ASSERT_TRUE(active.is_object());
  const fs::path localState = headset->localState;
  int round = 0;
  for (const char* forged : {R"({"packs":"x"})", "not json at all",
                             R"({"activePack": {"file": "../../../../etc/passwd"}})",
                             R"({"packs": [1, 2], "lastSession": 7})"}) {
    SCOPED_TRACE(forged);
    const std::string junk = "junk-" + std::to_string(++round) + ".plumbpack";
    headset.reset();
    std::ofstream(localState / "status.json") << forged;
    headset = started(root);
    ASSERT_TRUE(headset->alive()) << headset->ending();
    const json status = statusOn(localState);
    ASSERT_FALSE(status.is_discarded());
    ASSERT_TRUE(status.contains("rebuilt"));
    EXPECT_EQ(status["activePack"]["sha256"], active["sha256"]);  // found again in active/
    EXPECT_TRUE(fs::exists(localState / status["rebuilt"]["setAsideAs"].get<std::string>()));
    // It works on: a pack upload is judged and recorded.
    ASSERT_EQ(Portal(headset->httpPort).upload("\\LocalState\\packs", junk, "junk"), 200);
    EXPECT_EQ(verdictOn(localState, junk), "refused");
    ASSERT_NO_FATAL_FAILURE(expectUpAndRestarts(headset, root, forged));
    EXPECT_FALSE(statusOn(localState).contains("rebuilt"));  // the rebuilt file was good
  }
}

TEST(ServiceFaults, TheAppsOwnFilesAreNotWritableThroughThePortal) {
  test::TempDir dir;
  const fs::path root = dir.file("device");
  auto headset = started(root);
  Portal portal(headset->httpPort);
  ASSERT_EQ(portal.upload("\\LocalState\\packs", "site.plumbpack", bytesOf(samplePack())), 200);
  const json before =
      statusWhen(headset->localState, [](const json& s) { return s["activePack"].is_object(); });
  const std::string activeFile = before["activePack"]["file"];
  EXPECT_EQ(portal.upload("\\LocalState\\active", activeFile, "garbage"), 403);
  EXPECT_EQ(portal.upload("\\LocalState", "status.json", R"({"packs": []})"), 403);
  ASSERT_EQ(portal.upload("\\LocalState", "forged.json", R"({"packs": []})"), 200);
  EXPECT_EQ(portal.rename("\\LocalState", "forged.json", "status.json"), 403);
  EXPECT_EQ(portal.remove("\\LocalState\\active", activeFile), 403);
  EXPECT_EQ(portal.remove("\\LocalState", "status.json"), 403);
  EXPECT_EQ(sha256OfFile((headset->localState / "active" / activeFile).string()),
            before["activePack"]["sha256"]);
  EXPECT_EQ(statusOn(headset->localState)["activePack"], before["activePack"]);
  ASSERT_NO_FATAL_FAILURE(expectUpAndRestarts(headset, root, "writes to the app's own files"));
  EXPECT_EQ(statusOn(headset->localState)["activePack"]["sha256"], before["activePack"]["sha256"]);
}

TEST(ServiceFaults, CrossSiteRequestsOnPlainHttpAreRefused) {
  test::TempDir dir;
  const fs::path root = dir.file("device");
  auto headset = started(root);
  Portal portal(headset->httpPort);
  const std::string self = "http://127.0.0.1:" + std::to_string(headset->httpPort);
  EXPECT_EQ(portal.upload("\\LocalState", "evil.txt", "x", {{"Origin", "http://evil.example"}}),
            403);
  EXPECT_EQ(portal.upload("\\LocalState", "evil2.txt", "x",
                          {{"Referer", "http://evil.example/page.html"}}),
            403);
  EXPECT_FALSE(fs::exists(headset->localState / "evil.txt"));
  EXPECT_FALSE(fs::exists(headset->localState / "evil2.txt"));
  EXPECT_EQ(portal.upload("\\LocalState", "mine.txt", "x", {{"Origin", self}}), 200);
  EXPECT_EQ(portal.upload("\\LocalState", "script.txt", "x"), 200);  // curl sends no Origin
}

TEST(ServiceFaults, UploadsWithoutALengthAndLongNamesGetClearAnswers) {
  test::TempDir dir;
  const fs::path root = dir.file("device");
  auto headset = started(root);
  Portal portal(headset->httpPort);
  // Neither Content-Length nor chunked: answered at once (411), not after the read timeout.
  // (httplib's client always sends a length, so this one is written by hand.)
  const std::string answer =
      sendByHand(headset->httpPort,
                 "POST /api/filesystem/apps/file" + portal.query("\\LocalState", "&extract=false") +
                     " HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Basic " + kCredentials +
                     "\r\nContent-Type: multipart/form-data; boundary=x\r\n\r\n");
  EXPECT_EQ(answer.substr(0, 12), "HTTP/1.1 411") << answer.substr(0, 200);
  // 128 'é' are 128 characters (a valid name on the device) but 256 bytes, more than this
  // emulator's storage holds: the refusal says so, not "longer than 255 characters".
  std::string accents;
  for (int i = 0; i < 128; ++i) accents += "\xc3\xa9";
  EXPECT_EQ(portal.upload("\\LocalState", accents, "x"), 403);
  EXPECT_NE(portal.lastBody().find("256 bytes in UTF-8"), std::string::npos) << portal.lastBody();
  std::string fits;
  for (int i = 0; i < 120; ++i) fits += "\xc3\xa9";
  EXPECT_EQ(portal.upload("\\LocalState", fits, "x"), 200) << portal.lastBody();
  // A refused pack's reason names no absolute device path.
  ASSERT_EQ(portal.upload("\\LocalState\\packs", "junk.plumbpack", "junk"), 200);
  statusWhen(headset->localState, [](const json& s) { return !s["packs"].empty(); });
  const std::string text = test::readFile(headset->localState / "status.json");
  EXPECT_EQ(text.find(root.string()), std::string::npos) << text;
}

TEST(ServiceFaults, AFullDiskNeitherStopsItNorLosesItsLastGoodState) {
  test::TempDir dir;
  const fs::path root = dir.file("device");
  fs::create_directories(root);
  if (mount("tmpfs", root.c_str(), "tmpfs", 0, "size=4m") != 0) {
    if (geteuid() != 0)
      GTEST_SKIP() << "a small tmpfs needs root (CI and the README's set-up are root)";
    FAIL() << "cannot mount a tmpfs on " << root << ": " << std::strerror(errno)
           << " (ctest runs this test in a private mount namespace, unshare -m)";
  }
  struct Unmount {
    fs::path at;
    ~Unmount() { umount2(at.c_str(), MNT_DETACH); }
  } unmount{root};
  auto headset = started(root);
  const fs::path localState = headset->localState;
  Portal portal(headset->httpPort);
  const std::string pack = bytesOf(samplePack());
  ASSERT_EQ(portal.upload("\\LocalState\\packs", "site.plumbpack", pack), 200);
  const json good =
      statusWhen(localState, [](const json& s) { return s["activePack"].is_object(); });
  ASSERT_TRUE(good["activePack"].is_object());
  // A pack under the name the app ignores while it uploads.
  ASSERT_EQ(portal.upload("\\LocalState\\packs", "spare.plumbpack.uploading", pack), 200);
  // Something else fills the device's storage.
  const fs::path filler = localState / "sessions" / "filler.bin";
  {
    std::ofstream out(filler, std::ios::binary);
    const std::string block(1 << 14, 'x');
    while (out.write(block.data(), std::streamsize(block.size()))) {
    }
  }
  // The spare comes into view: the app can write neither its copy nor status.json.
  EXPECT_EQ(portal.rename("\\LocalState\\packs", "spare.plumbpack.uploading", "spare.plumbpack"),
            200);
  for (int i = 0; i < 40 && headset->alive(); ++i)  // 2 s for the worker to meet the full disk
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(headset->alive()) << "on a full disk it ended: " << headset->ending();
  EXPECT_TRUE(portal.answers());
  EXPECT_EQ(statusOn(localState)["activePack"], good["activePack"]);  // the last good state, whole
  EXPECT_EQ(portal.upload("\\LocalState", "more.bin", std::string(200000, 'y')), 507)
      << portal.lastBody();
  EXPECT_NE(portal.lastBody().find("device storage full"), std::string::npos);
  ASSERT_NO_FATAL_FAILURE(expectUpAndRestarts(headset, root, "a full disk"));
  EXPECT_EQ(statusOn(localState)["activePack"]["sha256"], good["activePack"]["sha256"]);
  // Room again: the next change is recorded.
  fs::remove(filler);
  ASSERT_EQ(Portal(headset->httpPort).upload("\\LocalState\\packs", "junk.plumbpack", "junk"), 200);
  EXPECT_EQ(verdictOn(localState, "junk.plumbpack"), "refused");
}

// A chunked upload refused part way (over the quota) ends its connection: what is left of the
// body, here holding what looks like requests, is never read as requests (it was: three "414
// URI Too Long" answers followed the 413). The refusal comes once the rest of the body is read
// and discarded.
TEST(ServiceFaults, ARefusedChunkedUploadEndsItsConnection) {
  test::TempDir dir;
  const fs::path root = dir.file("device");
  auto headset =
      std::make_unique<HeadsetProcess>(root, std::vector<std::string>{"--quota-mb", "1"});
  ASSERT_TRUE(headset->alive()) << headset->ending();
  Portal portal(headset->httpPort);
  const int fd = openConnection(headset->httpPort);
  ASSERT_GE(fd, 0);
  const std::string head =
      "POST /api/filesystem/apps/file" + portal.query("\\LocalState", "&extract=false") +
      " HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Basic " + kCredentials +
      "\r\nContent-Type: multipart/form-data; boundary=x\r\nTransfer-Encoding: chunked\r\n\r\n";
  const auto chunk = [](const std::string& bytes) {
    char size[32];
    std::snprintf(size, sizeof size, "%zx\r\n", bytes.size());
    return size + bytes + "\r\n";
  };
  std::string body = chunk(
      "--x\r\nContent-Disposition: form-data; name=\"file\"; filename=\"a.bin\"\r\n"
      "Content-Type: application/octet-stream\r\n\r\n");
  const std::string smuggled = "GET /api/app/packagemanager/packages HTTP/1.1\r\nHost: x\r\n\r\n";
  for (int i = 0; i < 40; ++i) body += chunk(std::string(65536, 'A') + smuggled);
  body += "0\r\n\r\n";  // the body ends, as a chunked body does: the refusal is answered then
  send(fd, head.data(), head.size(), MSG_NOSIGNAL);
  for (std::size_t at = 0; at < body.size();) {  // until the service stops reading
    const ssize_t sent = send(fd, body.data() + at, body.size() - at, MSG_NOSIGNAL);
    if (sent <= 0) break;
    at += std::size_t(sent);
  }
  const std::string reply = received(fd, 5000, false);
  close(fd);
  EXPECT_EQ(reply.substr(0, 12), "HTTP/1.1 413") << reply.substr(0, 300);
  std::size_t answers = 0;
  for (std::size_t at = reply.find("HTTP/1.1 "); at != std::string::npos;
       at = reply.find("HTTP/1.1 ", at + 1))
    ++answers;
  EXPECT_EQ(answers, 1u) << reply.substr(0, 600);
  ASSERT_NO_FATAL_FAILURE(expectUpAndRestarts(headset, root, "a refused chunked upload"));
}

}  // namespace
}  // namespace plumb
