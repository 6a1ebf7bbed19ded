#pragma once
// The Windows Device Portal subset a HoloLens 2 serves, as plumb-headset emulates it: the
// packages listing, known folders, and the App File Explorer API (list, download, upload,
// delete, rename) over the app's LocalState. Parameter names and answers are the real ones
// (FIELD-FACTS.md), so a client that works here works on a HoloLens.
//
// Security as on the device: HTTPS with the device's certificate; basic authentication with
// growing delays after repeated failures; the CSRF-Token cookie and X-CSRF-Token header on
// every non-GET request over HTTPS; plain HTTP on loopback only, when asked. Uploads stream to
// a temporary file outside LocalState and appear whole or not at all; a storage quota bounds
// them. The HTTP server's own limits (connections per client, header size and deadline) are
// HttpServer's.
//
// libmicrohttpd and OpenSSL stay behind this header.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "service/DeviceCertificate.h"

namespace plumb::service {

struct PortalConfig {
  std::filesystem::path root;          ///< The app's LocalAppData folder (it holds LocalState).
  std::filesystem::path uploadFolder;  ///< Temporary files, outside LocalState, same disk.
  std::string packageName = "Plumb";
  std::string packageFullName;
  std::string user;
  std::string password;
  std::uint64_t quotaBytes = 8ull << 30;  ///< Most that LocalState may hold.
  /// Failed logins (per address, per user) before the next attempt must wait; each further
  /// failure doubles the wait, from `firstDelaySeconds` up to `maxDelaySeconds` per address and
  /// `maxUserDelaySeconds` per user (see LoginThrottle). An early attempt gets 429 at once.
  int freeFailures = 3;
  double firstDelaySeconds = 0.5;
  double maxDelaySeconds = 8.0;
  double maxUserDelaySeconds = 2.0;
  /// Called after an upload or rename has put files in `folder` (a LocalState folder).
  std::function<void(const std::filesystem::path& folder)> onFilesChanged;
};

class PortalServer {
 public:
  explicit PortalServer(PortalConfig config);
  ~PortalServer();
  PortalServer(const PortalServer&) = delete;
  PortalServer& operator=(const PortalServer&) = delete;

  /// Starts serving HTTPS on host:port (0: any free port) with `certificate`; returns the port.
  /// Throws plumb::Error(InvalidArgument) when it cannot listen there.
  int startHttps(const std::string& host, int port, const DeviceCertificate& certificate);
  /// Starts serving plain HTTP on 127.0.0.1:port (the USB-style port); returns the port.
  int startHttp(int port);
  /// Stops both servers and waits for them.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plumb::service
