// The headset service's HTTP server under connections that abuse it (ctest -L fault): idle and
// slow connections from many addresses, one client opening many, headers that trickle in or
// never end, and an early refusal of an upload the client is still sending. A legitimate
// client is answered throughout, and the service stays up. Each case failed on the server as
// it was before (cpp-httplib: a worker per connection, no header deadline or limits).

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "TestSupport.h"
#include "app/HeadsetProcess.h"
#include "app/service/RawHttp.h"

// Its pkg-config flags turn TLS on, for the clients of the HTTPS port.
#include <httplib.h>

namespace plumb {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using test::closedByPeer;
using test::HeadsetProcess;
using test::kCredentials;
using test::openConnection;
using test::received;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The latency of one legitimate request from 127.0.0.1 (seconds; -1 when it got no 200 within
// 10 s).
double legitimateLatency(int port, bool tls) {
  const auto ask = [](auto& client) {
    client.set_basic_auth("coordinator", "s3cret");
    client.set_connection_timeout(10, 0);
    client.set_read_timeout(10, 0);
    const auto start = Clock::now();
    const auto r = client.Get("/api/app/packagemanager/packages");
    return r && r->status == 200 ? secondsSince(start) : -1.0;
  };
  if (tls) {
    httplib::SSLClient client("127.0.0.1", port);
    client.enable_server_certificate_verification(false);
    return ask(client);
  }
  httplib::Client client("127.0.0.1", port);
  return ask(client);
}

// 127.0.<group>.<1 + i>: one of many clients.
std::string clientAddress(int group, int i) {
  return "127.0." + std::to_string(group + i / 250) + "." + std::to_string(1 + i % 250);
}

// A peak figure of the service's memory, from /proc (kB).
long memoryKb(pid_t pid, const char* field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field, 0) == 0) return std::stol(line.substr(std::strlen(field) + 1));
  return -1;
}

class ServiceConnections : public ::testing::Test {
 protected:
  void SetUp() override {
    std::signal(SIGPIPE, SIG_IGN);  // the service closes connections the test still writes to
    headset_ = std::make_unique<HeadsetProcess>(dir_.file("device"));
    ASSERT_TRUE(headset_->alive()) << headset_->ending();
    ASSERT_GT(headset_->httpPort, 0);
  }
  void TearDown() override {
    if (!headset_) return;
    ASSERT_TRUE(headset_->alive()) << "it ended: " << headset_->ending();
    EXPECT_GE(legitimateLatency(headset_->httpPort, false), 0) << "it no longer answers";
  }
  std::string statusLine(const std::string& reply) { return reply.substr(0, 12); }

  test::TempDir dir_;
  std::unique_ptr<HeadsetProcess> headset_;
};

// 200 idle and 20 slow connections, each from an address of its own (so that no per-client
// limit applies): none of them holds a thread, and a legitimate request is answered at once.
TEST_F(ServiceConnections, IdleAndSlowConnectionsDoNotKeepOthersWaiting) {
  for (const bool tls : {true, false}) {
    SCOPED_TRACE(tls ? "HTTPS" : "HTTP");
    const int port = tls ? headset_->port : headset_->httpPort;
    std::vector<int> idle, slow;
    idle.reserve(200);
    slow.reserve(20);
    for (int i = 0; i < 200; ++i) idle.push_back(openConnection(port, clientAddress(1, i).c_str()));
    for (int i = 0; i < 20; ++i) {
      slow.push_back(openConnection(port, clientAddress(10, i).c_str()));
      const std::string start = tls ? std::string("\x16\x03\x01") : "GET / HTTP/1.1\r\n";
      send(slow.back(), start.data(), start.size(), MSG_NOSIGNAL);
    }
    std::atomic<bool> holding{true};
    std::thread feeder([&] {  // a header line (or a byte of handshake) every 2 s
      while (holding) {
        for (int fd : slow) send(fd, "X", 1, MSG_NOSIGNAL);
        for (int i = 0; i < 20 && holding; ++i) std::this_thread::sleep_for(milliseconds(100));
      }
    });
    std::this_thread::sleep_for(milliseconds(500));  // all of them held
    int held = 0;
    for (int fd : idle) held += fd >= 0 && !closedByPeer(fd);
    const double latency = legitimateLatency(port, tls);
    std::printf(
        "%s: a legitimate request answered in %.3f s while %d idle and 20 slow connections "
        "were held\n",
        tls ? "HTTPS" : "HTTP", latency, held);
    EXPECT_EQ(held, 200) << "idle connections from 200 clients are held, not refused";
    EXPECT_GE(latency, 0) << "no answer within 10 s";
    holding = false;
    feeder.join();
    for (int fd : idle) close(fd);
    for (int fd : slow) close(fd);
  }
}

// One client that opens 100 connections keeps 32 of them; the others are closed at once, and
// everyone else is still answered.
TEST_F(ServiceConnections, OneClientCannotTakeEveryConnection) {
  std::vector<int> mine;
  mine.reserve(100);
  for (int i = 0; i < 100; ++i) mine.push_back(openConnection(headset_->httpPort, "127.0.0.2"));
  std::this_thread::sleep_for(milliseconds(500));
  int held = 0;
  for (int fd : mine) held += fd >= 0 && !closedByPeer(fd);
  const double latency = legitimateLatency(headset_->httpPort, false);
  std::printf("one client opened 100 connections: %d held; another answered in %.3f s\n", held,
              latency);
  EXPECT_LE(held, 32);
  EXPECT_GT(held, 0);
  EXPECT_GE(latency, 0);
  for (int fd : mine) close(fd);
}

// A request whose headers trickle in, a line every half second (never idle long enough for the
// idle timeout), is cut once its headers are 10 s late.
TEST_F(ServiceConnections, HeadersThatTrickleAreCutAtTheirDeadline) {
  const int fd = openConnection(headset_->httpPort, "127.0.0.3");
  ASSERT_GE(fd, 0);
  const std::string start = "GET /api/app/packagemanager/packages HTTP/1.1\r\nHost: x\r\n";
  send(fd, start.data(), start.size(), MSG_NOSIGNAL);
  const auto begun = Clock::now();
  bool cut = false;
  while (!cut && secondsSince(begun) < 30) {
    std::this_thread::sleep_for(milliseconds(500));
    cut = closedByPeer(fd) || send(fd, "X-Pad: y\r\n", 10, MSG_NOSIGNAL) < 0;
  }
  const double after = secondsSince(begun);
  close(fd);
  std::printf("headers sent a line every 0.5 s: connection cut after %.1f s\n", after);
  EXPECT_TRUE(cut) << "still open after 30 s";
  EXPECT_LT(after, 20.0);
}

// Too many headers, or too many bytes of them, are answered 431; 40 MB of headers cost the
// service little memory (it grew by 70 MB and answered them before).
TEST_F(ServiceConnections, HeadersAreLimitedInCountAndSize) {
  const std::string line =
      "GET /api/app/packagemanager/packages HTTP/1.1\r\nHost: x\r\n"
      "Authorization: Basic " +
      std::string(kCredentials) + "\r\n";
  std::string many = line;
  for (int i = 0; i < 200; ++i) many += "X-" + std::to_string(i) + ": v\r\n";
  EXPECT_EQ(statusLine(test::sendByHand(headset_->httpPort, many + "\r\n")), "HTTP/1.1 431");
  const std::string large = line + "X-Large: " + std::string(20 << 10, 'v') + "\r\n\r\n";
  EXPECT_EQ(statusLine(test::sendByHand(headset_->httpPort, large)), "HTTP/1.1 431");

  const long before = memoryKb(headset_->pid(), "VmHWM:");
  const int fd = openConnection(headset_->httpPort);
  ASSERT_GE(fd, 0);
  send(fd, line.data(), line.size(), MSG_NOSIGNAL);
  const std::string header = "X-Flood: " + std::string(1000, 'f') + "\r\n";
  std::size_t sent = 0;
  for (int i = 0; i < 40000; ++i) {  // 40 MB, or until the service stops reading
    if (send(fd, header.data(), header.size(), MSG_NOSIGNAL) <= 0) break;
    sent += header.size();
  }
  const std::string reply = received(fd, 2000, true);
  close(fd);
  const long grew = memoryKb(headset_->pid(), "VmHWM:") - before;
  std::printf("a flood of headers: %zu bytes sent before it stopped reading; peak grew %ld kB\n",
              sent, grew);
  EXPECT_EQ(statusLine(reply), "HTTP/1.1 431") << reply.substr(0, 200);
  EXPECT_LT(grew, 16 << 10);
}

// The statuses curl reports for `times` uploads of `file` (curl's "000": no answer).
std::vector<std::string> curlStatuses(const std::string& options, const std::string& file,
                                      const std::string& url, int times) {
  std::vector<std::string> statuses;
  const std::string command = "curl -sk -o /dev/null -w '%{http_code}' -u coordinator:s3cret " +
                              options + " -F 'file=@" + file + "' '" + url + "'";
  for (int i = 0; i < times; ++i) {
    FILE* curl = popen(command.c_str(), "r");
    if (curl == nullptr) return statuses;
    char status[16] = {};
    const std::size_t got = std::fread(status, 1, sizeof status - 1, curl);
    pclose(curl);
    statuses.emplace_back(status, got);
  }
  return statuses;
}

// An upload refused before its body is read (cross-site on plain HTTP, without a CSRF token
// over HTTPS) reaches a client that does not wait for "100 Continue" and is still sending: the
// body is discarded first. Over HTTPS, curl saw the connection reset (status 000) instead, in
// about half of its tries.
TEST_F(ServiceConnections, AnEarlyRefusalReachesAClientStillSending) {
  const std::string query =
      "/api/filesystem/apps/file?knownfolderid=LocalAppData&"
      "packagefullname=x&path=%5CLocalState&extract=false";
  for (const int megabytes : {3, 30}) {
    const std::string file = dir_.file(std::to_string(megabytes) + ".bin");
    {
      std::ofstream out(file, std::ios::binary);
      const std::string block(1 << 20, 'b');
      for (int i = 0; i < megabytes; ++i) out.write(block.data(), std::streamsize(block.size()));
    }
    for (const bool tls : {true, false}) {
      const std::string url = (tls ? "https://127.0.0.1:" + std::to_string(headset_->port)
                                   : "http://127.0.0.1:" + std::to_string(headset_->httpPort)) +
                              query;
      const std::string options =
          tls ? "-H 'Expect:'" : "-H 'Expect:' -H 'Origin: http://x.example'";
      const std::vector<std::string> statuses = curlStatuses(options, file, url, 8);
      std::string seen;
      for (const std::string& status : statuses) seen += status + " ";
      std::printf("%s, a %d MB upload refused before its body, 8 times: %s\n",
                  tls ? "HTTPS" : "HTTP", megabytes, seen.c_str());
      EXPECT_EQ(std::count(statuses.begin(), statuses.end(), "403"), 8) << seen;
    }
  }
  EXPECT_TRUE(fs::is_empty(headset_->localState / "packs"));
}

}  // namespace
}  // namespace plumb
