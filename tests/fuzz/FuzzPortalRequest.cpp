// libFuzzer target: the headset service's HTTP request handling (HttpServer on libmicrohttpd
// and the Device Portal on top, plain HTTP) must answer any bytes a client sends with a
// well-formed answer or by closing, and never crash, leak exception text or let an exception
// escape a handler; after each input a legitimate request must still be answered. Build with
// the `fuzz` preset (clang).
//
// An input is what one client sends on one connection, as it is: requests, headers, bodies.
// The portal serves a fresh LocalState in a temporary folder (user "coordinator", password
// "s3cret", package kPackage below, a 1 MB quota). tools/fuzz/portal-seeds.py writes seeds:
// every API call the portal answers, uploads plain and chunked, and refusals.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "service/PortalServer.h"

namespace {

namespace fs = std::filesystem;

constexpr const char* kPackage = "Plumb.Fuzz_1.0.0.0_x64__fuzz";

// The portal every input goes to, started once and stopped (its LocalState removed) at exit.
class Portal {
 public:
  Portal() {
    std::string pattern = (fs::temp_directory_path() / "plumb-fuzz-portal-XXXXXX").string();
    root_ = mkdtemp(pattern.data());
    plumb::service::PortalConfig config;
    config.root = root_ / "LocalAppData";
    config.uploadFolder = root_ / "uploads";
    config.packageFullName = kPackage;
    config.user = "coordinator";
    config.password = "s3cret";
    config.quotaBytes = 1 << 20;
    config.freeFailures = 1 << 30;  // no back-off: each input is judged on its own
    server_ = std::make_unique<plumb::service::PortalServer>(config);
    const fs::path localState = config.root / "LocalState";
    fs::create_directories(localState / "packs");
    fs::create_directories(localState / "sessions");
    std::ofstream(localState / "packs" / "site.plumbpack") << "a pack to download";
    port_ = server_->startHttp(0);
  }
  ~Portal() {
    server_.reset();
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  Portal(const Portal&) = delete;
  Portal& operator=(const Portal&) = delete;
  int port() const { return port_; }

 private:
  fs::path root_;
  std::unique_ptr<plumb::service::PortalServer> server_;
  int port_ = 0;
};

Portal& portal() {
  static Portal p;
  return p;
}

int connectTo(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(std::uint16_t(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// What the server sends until it closes, or falls quiet: 50 ms after it said something, 0.5 s
// when it says nothing. (libmicrohttpd keeps some connections open until their idle timeout,
// one with a NUL byte in its headers or one answered after the client half-closed; that holds
// no thread, and the probe after each input shows that the server still answers.)
std::string replyOn(int fd) {
  std::string reply;
  const auto start = std::chrono::steady_clock::now();
  char buffer[16384];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 50) <= 0) {
      if (!reply.empty() ||
          std::chrono::steady_clock::now() - start > std::chrono::milliseconds(500))
        return reply;
      continue;
    }
    const ssize_t got = recv(fd, buffer, sizeof buffer, 0);
    if (got <= 0) return reply;
    reply.append(buffer, std::size_t(got));
  }
}

// Closes with a reset, so that the server drops the connection at once.
void resetAndClose(int fd) {
  linger abort{1, 0};
  setsockopt(fd, SOL_SOCKET, SO_LINGER, &abort, sizeof abort);
  close(fd);
}

}  // namespace

// Whether a legitimate request on a new connection is answered 200 within 5 s.
bool stillAnswers(int port) {
  const int fd = connectTo(port);
  if (fd < 0) return false;
  static const std::string probe =
      "GET /api/app/packagemanager/packages HTTP/1.1\r\nHost: 127.0.0.1\r\n"
      "Authorization: Basic Y29vcmRpbmF0b3I6czNjcmV0\r\nConnection: close\r\n\r\n";
  send(fd, probe.data(), probe.size(), MSG_NOSIGNAL);
  std::string reply;
  char buffer[4096];
  pollfd p{fd, POLLIN, 0};
  while (reply.find("\r\n") == std::string::npos && poll(&p, 1, 5000) > 0) {
    const ssize_t got = recv(fd, buffer, sizeof buffer, 0);
    if (got <= 0) break;
    reply.append(buffer, std::size_t(got));
  }
  resetAndClose(fd);
  return reply.rfind("HTTP/1.1 200", 0) == 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const int fd = connectTo(portal().port());
  if (fd < 0) __builtin_trap();  // the server no longer accepts
  std::size_t at = 0;
  while (at < size) {
    const ssize_t sent = send(fd, data + at, size - at, MSG_NOSIGNAL);
    if (sent <= 0) break;  // the server closed: what it said is still read below
    at += std::size_t(sent);
  }
  shutdown(fd, SHUT_WR);
  const std::string reply = replyOn(fd);
  resetAndClose(fd);
  // Whatever comes back is HTTP, and no answer carries what an escaped exception says.
  if (!reply.empty() && reply.rfind("HTTP/1.", 0) != 0) __builtin_trap();
  if (reply.find("the request could not be handled") != std::string::npos) __builtin_trap();
  if (reply.find("EXCEPTION_WHAT") != std::string::npos) __builtin_trap();
  if (!stillAnswers(portal().port())) __builtin_trap();  // stuck, or it no longer accepts
  return 0;
}
