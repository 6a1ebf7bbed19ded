#pragma once
// Connections written by hand to the headset service's ports, as an attacker (or a client
// library the tests do not control) would: raw sockets from a chosen loopback address, bytes
// sent as they are, and what comes back.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <string>

namespace plumb::test {

// "coordinator:s3cret" in base64, for requests written by hand.
constexpr const char* kCredentials = "Y29vcmRpbmF0b3I6czNjcmV0";

/// A TCP connection to 127.0.0.1:port from `source` (any 127.x.y.z address: the loopback
/// network is all local, so each can play another client); -1 when it cannot connect.
inline int openConnection(int port, const char* source = "127.0.0.1") {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in from{};
  from.sin_family = AF_INET;
  inet_pton(AF_INET, source, &from.sin_addr);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(std::uint16_t(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (bind(fd, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0 ||
      connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

/// What comes back on `fd` until it closes, nothing comes for `quietMs`, or (with
/// `headersOnly`) the first answer's headers are in.
inline std::string received(int fd, int quietMs, bool headersOnly) {
  std::string reply;
  pollfd p{fd, POLLIN, 0};
  char buffer[4096];
  while (poll(&p, 1, quietMs) > 0) {
    const ssize_t got = recv(fd, buffer, sizeof buffer, 0);
    if (got <= 0) break;
    reply.append(buffer, std::size_t(got));
    if (headersOnly && reply.find("\r\n\r\n") != std::string::npos) break;
  }
  return reply;
}

/// Whether the service has closed `fd` (it reads the end of the stream, or an error, at once).
inline bool closedByPeer(int fd) {
  pollfd p{fd, POLLIN, 0};
  if (poll(&p, 1, 0) <= 0) return false;
  char byte = 0;
  return recv(fd, &byte, 1, MSG_PEEK | MSG_DONTWAIT) <= 0;
}

/// Sends `request` on a new connection and returns the answer's head (at most 10 s).
inline std::string sendByHand(int port, const std::string& request) {
  const int fd = openConnection(port);
  if (fd < 0) return {};
  std::string reply;
  if (send(fd, request.data(), request.size(), MSG_NOSIGNAL) == ssize_t(request.size()))
    reply = received(fd, 10000, true);
  close(fd);
  return reply;
}

}  // namespace plumb::test
