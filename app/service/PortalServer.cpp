#include "service/PortalServer.h"

#include <httplib.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/rand.h>
#include <strings.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "headset/common/Error.h"
#include "service/LocalStatePath.h"
#include "service/LoginThrottle.h"

namespace plumb::service {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr const char* kFilesPattern = "/api/filesystem/apps/file";
constexpr std::size_t kWorkers = 256;      ///< Per port.
constexpr time_t kReadTimeoutSeconds = 5;  ///< Between two reads of a request, headers or body.
/// Connections the kernel queues until they are accepted. Debian's httplib (a shared library)
/// listens with 5, so a burst of connections (an attacker's, say) fills the queue and a
/// legitimate client's waits out a SYN retry (1 s, then 3 s).
constexpr int kListenBacklog = 1024;

const char* statusText(int status) {
  switch (status) {
    case 400:
      return "Bad Request";
    case 401:
      return "Unauthorized";
    case 403:
      return "Forbidden";
    case 404:
      return "Not Found";
    case 409:
      return "Conflict";
    case 411:
      return "Length Required";
    case 413:
      return "Payload Too Large";
    case 429:
      return "Too Many Requests";
    case 507:
      return "Insufficient Storage";
    default:
      return "Internal Server Error";
  }
}

// What the device answers on an error: a JSON body with the reason.
void fail(httplib::Response& res, int status, const std::string& reason) {
  res.status = status;
  res.set_content(json{{"Code", status},
                       {"CodeText", statusText(status)},
                       {"Reason", reason},
                       {"Success", false}}
                      .dump(),
                  "application/json");
}

// As fail, for a request whose body is not read to its end: the answer is written whole, and
// then the connection ends, so that what is left of the body is never read as requests.
// (httplib keeps a connection open unless the client asked otherwise; a content provider that
// reports failure once it has written everything is its one way to end it from a handler.)
void failAndClose(httplib::Response& res, int status, const std::string& reason) {
  fail(res, status, reason);
  auto body = std::make_shared<std::string>(std::move(res.body));
  res.body.clear();
  res.set_content_provider(body->size(), "application/json",
                           [body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             sink.write(body->data() + offset, length);
                             return false;  // written: now end the connection
                           });
}

std::string randomHex(std::size_t bytes) {
  std::vector<unsigned char> raw(bytes);
  RAND_bytes(raw.data(), int(raw.size()));
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char b : raw) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out;
}

std::string cookieValue(const httplib::Request& req, const std::string& name) {
  const std::string cookies = req.get_header_value("Cookie");
  std::size_t at = 0;
  while (at < cookies.size()) {
    std::size_t end = cookies.find(';', at);
    if (end == std::string::npos) end = cookies.size();
    std::string pair = cookies.substr(at, end - at);
    const std::size_t first = pair.find_first_not_of(' ');
    pair = first == std::string::npos ? "" : pair.substr(first);
    if (pair.rfind(name + "=", 0) == 0) return pair.substr(name.size() + 1);
    at = end + 1;
  }
  return {};
}

// "user:password" from an Authorization header ("" when it is not basic authentication).
std::string basicCredentials(const std::string& header) {
  if (header.size() < 6 || strncasecmp(header.c_str(), "Basic ", 6) != 0) return {};
  std::string encoded = header.substr(6);
  while (!encoded.empty() && encoded.back() == ' ') encoded.pop_back();
  if (encoded.empty() || encoded.size() % 4 != 0 || encoded.size() > 4096) return {};
  std::string decoded(encoded.size() / 4 * 3, '\0');
  const int size =
      EVP_DecodeBlock(reinterpret_cast<unsigned char*>(decoded.data()),
                      reinterpret_cast<const unsigned char*>(encoded.data()), int(encoded.size()));
  if (size < 0) return {};
  std::size_t padding = 0;
  while (padding < 2 && encoded[encoded.size() - 1 - padding] == '=') ++padding;
  decoded.resize(std::size_t(size) - padding);
  return decoded;
}

bool equalInConstantTime(const std::string& a, const std::string& b) {
  return a.size() == b.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

std::uint64_t fileTime(const fs::path& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return 0;
  // FILETIME: 100 ns units since 1601-01-01 UTC.
  return (std::uint64_t(st.st_mtim.tv_sec) + 11644473600ull) * 10000000ull +
         std::uint64_t(st.st_mtim.tv_nsec) / 100;
}

std::uint64_t folderBytes(const fs::path& folder) {
  std::uint64_t total = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) total += it->file_size(ec);
  }
  return total;
}

// The origin ("http://host:port") a Referer names, or the Origin header itself.
std::string originOf(const httplib::Request& req) {
  if (req.has_header("Origin")) return req.get_header_value("Origin");
  std::string referer = req.get_header_value("Referer");
  const std::size_t scheme = referer.find("://");
  if (scheme == std::string::npos) return referer;
  return referer.substr(0, referer.find('/', scheme + 3));
}

// Whether every query parameter (name and value) is UTF-8, as the file names they carry must be.
bool utf8Parameters(const httplib::Request& req) {
  if (!validUtf8(req.path)) return false;
  return std::all_of(req.params.begin(), req.params.end(),
                     [](const auto& p) { return validUtf8(p.first) && validUtf8(p.second); });
}

}  // namespace

struct PortalServer::Impl {
  PortalConfig config;
  std::unique_ptr<httplib::SSLServer> https;
  std::unique_ptr<httplib::Server> http;
  std::vector<std::thread> threads;

  LoginThrottle throttle;
  std::mutex csrfMutex;
  std::map<std::string, Clock::time_point> csrfTokens;  ///< Issued by this run.
  std::mutex writeMutex;                                ///< One change to LocalState at a time.

  explicit Impl(PortalConfig c)
      : config(std::move(c)),
        throttle({config.freeFailures, config.firstDelaySeconds, config.maxDelaySeconds,
                  config.maxUserDelaySeconds}) {}

  // --- security -------------------------------------------------------------------------

  enum class Login { Ok, Missing, Wrong, Throttled };

  /// Whether the request's credentials are right; `retryAfter` the seconds to wait when the
  /// attempt came inside its back-off window (then the password is not even checked).
  Login login(const httplib::Request& req, int& retryAfter) {
    // A request without credentials is how every browser starts (it asks after the 401); only
    // wrong credentials count as a failed attempt.
    if (!req.has_header("Authorization")) return Login::Missing;
    const std::string credentials = basicCredentials(req.get_header_value("Authorization"));
    const std::string user = credentials.substr(0, credentials.find(':'));
    const auto now = LoginThrottle::Clock::now();
    if (const double wait = throttle.waitSeconds(req.remote_addr, user, now); wait > 0) {
      retryAfter = int(std::ceil(wait));
      return Login::Throttled;
    }
    if (equalInConstantTime(credentials, config.user + ":" + config.password)) {
      throttle.succeeded(req.remote_addr);
      return Login::Ok;
    }
    throttle.failed(req.remote_addr, user, now);
    return Login::Wrong;
  }

  bool knownCsrfToken(const std::string& token) {
    std::lock_guard<std::mutex> lock(csrfMutex);
    const auto it = csrfTokens.find(token);
    return it != csrfTokens.end() && Clock::now() - it->second < std::chrono::hours(12);
  }

  std::string issueCsrfToken() {
    std::lock_guard<std::mutex> lock(csrfMutex);
    if (csrfTokens.size() > 4096) csrfTokens.clear();
    std::string token = randomHex(32);
    csrfTokens[token] = Clock::now();
    return token;
  }

  httplib::Server::HandlerResponse guard(const httplib::Request& req, httplib::Response& res,
                                         bool overHttps) {
    const bool hasBody = req.method != "GET" && req.method != "HEAD";
    if (hasBody) res.set_header("Connection", "close");  // an unread body ends the connection
    int retryAfter = 0;
    const Login who = login(req, retryAfter);
    if (who == Login::Throttled) {
      res.set_header("Retry-After", std::to_string(retryAfter));
      fail(res, 429, "too many failed logins; try again in " + std::to_string(retryAfter) + " s");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (who != Login::Ok) {
      res.set_header("WWW-Authenticate", "Basic realm=\"Windows Device Portal\"");
      fail(res, 401, "authentication required");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (!utf8Parameters(req)) {
      fail(res, 400, "the request's parameters are not UTF-8");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (!overHttps) {
      // Plain HTTP has no CSRF token: a browser's cross-site request names its origin, and a
      // state change from another origin is refused. Scripted clients send none.
      const std::string origin = originOf(req);
      if (hasBody && !origin.empty() && origin != "http://" + req.get_header_value("Host")) {
        fail(res, 403, "a request from another site (" + origin + ") is refused");
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    }
    const std::string cookie = cookieValue(req, "CSRF-Token");
    if (!hasBody) {
      if (cookie.empty() || !knownCsrfToken(cookie))
        res.set_header("Set-Cookie", "CSRF-Token=" + issueCsrfToken() + "; Path=/; Secure");
      return httplib::Server::HandlerResponse::Unhandled;
    }
    const std::string header = req.get_header_value("X-CSRF-Token");
    if (header.empty() || !equalInConstantTime(header, cookie) || !knownCsrfToken(header)) {
      fail(res, 403, header.empty() ? "missing X-CSRF-Token header" : "stale or wrong CSRF token");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  }

  // --- parameters -----------------------------------------------------------------------

  // The package and known folder every file request names; false (and an answer) when wrong.
  bool appFolderParameters(const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("knownfolderid")) {
      fail(res, 400, "missing parameter knownfolderid");
      return false;
    }
    const std::string folder = req.get_param_value("knownfolderid");
    if (folder != "LocalAppData") {
      fail(res, 404, "known folder '" + folder + "' is not available");
      return false;
    }
    if (!req.has_param("packagefullname")) {
      fail(res, 400, "packagefullname is required for LocalAppData");
      return false;
    }
    if (req.get_param_value("packagefullname") != config.packageFullName) {
      fail(res, 404, "package '" + req.get_param_value("packagefullname") + "' is not installed");
      return false;
    }
    return true;
  }

  std::optional<ConfinedPath> folderParameter(const httplib::Request& req, httplib::Response& res) {
    if (!appFolderParameters(req, res)) return std::nullopt;
    std::string why;
    auto folder = confineFolder(config.root, req.get_param_value("path"), why);
    if (!folder) fail(res, 403, "path refused: " + why);
    return folder;
  }

  std::optional<ConfinedPath> fileParameter(const httplib::Request& req, httplib::Response& res,
                                            const char* name = "filename") {
    if (!appFolderParameters(req, res)) return std::nullopt;
    if (!req.has_param(name)) {
      fail(res, 400, std::string("missing parameter ") + name);
      return std::nullopt;
    }
    std::string why;
    auto file =
        confineFile(config.root, req.get_param_value("path"), req.get_param_value(name), why);
    if (!file) fail(res, 403, std::string(name) + " refused: " + why);
    return file;
  }

  // The app's own files, which the portal serves but never changes: the verified active pack
  // and status.json (README: the active pack is always whole and verified).
  bool appOwned(const ConfinedPath& target) const {
    const fs::path localState = config.root / "LocalState";
    const fs::path relative = target.path.lexically_relative(localState);
    const auto first = relative.begin();
    return first != relative.end() && (*first == "active" || relative == "status.json");
  }

  bool refuseAppOwned(const ConfinedPath& target, httplib::Response& res) const {
    if (!appOwned(target)) return false;
    fail(res, 403, "\\LocalState\\active and status.json are the app's own; only it writes them");
    return true;
  }

  // --- answers --------------------------------------------------------------------------

  void packages(httplib::Response& res) const {
    const std::string family = config.packageFullName.substr(0, config.packageFullName.find('_')) +
                               "_" +
                               config.packageFullName.substr(config.packageFullName.rfind('_') + 1);
    json package = {{"Name", config.packageName},
                    {"PackageFamilyName", family},
                    {"PackageFullName", config.packageFullName},
                    {"PackageOrigin", 3},
                    {"PackageRelativeId", family + "!App"},
                    {"Publisher", "CN=Plumb"},
                    {"CanUninstall", true},
                    {"IsXAP", false}};
    res.set_content(json{{"InstalledPackages", json::array({package})}}.dump(), "application/json");
  }

  void listFiles(const httplib::Request& req, httplib::Response& res) {
    if (!appFolderParameters(req, res)) return;
    const std::string path = req.get_param_value("path");
    json items = json::array();
    if (path.find_first_not_of("\\/") == std::string::npos) {
      // The package folder itself: only LocalState is served.
      items.push_back({{"CurrentDir", ""},
                       {"DateCreated", fileTime(config.root / "LocalState")},
                       {"FileSize", 0},
                       {"Id", "LocalState"},
                       {"Name", "LocalState"},
                       {"SubPath", "\\LocalState"},
                       {"Type", 16}});
      res.set_content(json{{"Items", items}}.dump(), "application/json");
      return;
    }
    std::string why;
    const auto folder = confineFolder(config.root, path, why);
    if (!folder) return fail(res, 403, "path refused: " + why);
    std::error_code ec;
    if (!fs::is_directory(folder->path, ec)) return fail(res, 404, "no such folder");
    std::vector<fs::directory_entry> entries;
    for (fs::directory_iterator it(folder->path, ec), end; !ec && it != end; it.increment(ec))
      entries.push_back(*it);
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
      return a.path().filename() < b.path().filename();
    });
    for (const fs::directory_entry& entry : entries) {
      const std::string name = entry.path().filename().string();
      const bool isFolder = entry.is_directory(ec);
      items.push_back({{"CurrentDir", folder->wdpFolder},
                       {"DateCreated", fileTime(entry.path())},
                       {"FileSize", isFolder ? 0 : std::uint64_t(entry.file_size(ec))},
                       {"Id", name},
                       {"Name", name},
                       {"SubPath", folder->wdpFolder + "\\" + name},
                       {"Type", isFolder ? 16 : 32}});
    }
    res.set_content(json{{"Items", items}}.dump(), "application/json");
  }

  void download(const httplib::Request& req, httplib::Response& res) {
    const auto file = fileParameter(req, res);
    if (!file) return;
    std::error_code ec;
    if (!fs::is_regular_file(file->path, ec)) return fail(res, 404, "no such file");
    auto stream = std::make_shared<std::ifstream>(file->path, std::ios::binary);
    const std::uint64_t size = fs::file_size(file->path, ec);
    if (!*stream || ec) return fail(res, 404, "cannot open the file");
    res.set_content_provider(
        size, "application/octet-stream",
        [stream](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
          char buffer[1 << 16];
          stream->seekg(std::streamoff(offset));
          const std::size_t want = std::min(length, sizeof buffer);
          stream->read(buffer, std::streamsize(want));
          const std::streamsize got = stream->gcount();
          if (got <= 0) return false;
          return sink.write(buffer, std::size_t(got));
        });
  }

  void remove(const httplib::Request& req, httplib::Response& res) {
    const auto file = fileParameter(req, res);
    if (!file || refuseAppOwned(*file, res)) return;
    std::lock_guard<std::mutex> lock(writeMutex);
    std::error_code ec;
    const auto status = fs::symlink_status(file->path, ec);
    if (ec || status.type() == fs::file_type::not_found) return fail(res, 404, "no such file");
    if (status.type() == fs::file_type::directory) {
      // An emulator convenience: an emptied session folder can go too (never LocalState's
      // own top-level folders).
      if (file->wdpFolder == "\\LocalState") return fail(res, 403, "the app's folders stay");
      if (!fs::is_empty(file->path, ec)) return fail(res, 409, "the folder is not empty");
    }
    if (!fs::remove(file->path, ec) || ec) return fail(res, 500, "cannot delete: " + ec.message());
    res.status = 200;
  }

  void rename(const httplib::Request& req, httplib::Response& res) {
    const auto from = fileParameter(req, res);
    if (!from) return;
    const auto to = fileParameter(req, res, "newfilename");
    if (!to || refuseAppOwned(*from, res) || refuseAppOwned(*to, res)) return;
    std::lock_guard<std::mutex> lock(writeMutex);
    std::error_code ec;
    if (!fs::is_regular_file(from->path, ec)) return fail(res, 404, "no such file");
    if (fs::exists(to->path, ec)) return fail(res, 409, "a file with the new name exists");
    fs::rename(from->path, to->path, ec);
    if (ec) return fail(res, 500, "cannot rename: " + ec.message());
    res.status = 200;
    if (config.onFilesChanged) config.onFilesChanged(to->path.parent_path());
  }

  void upload(const httplib::Request& req, httplib::Response& res,
              const httplib::ContentReader& reader) {
    const auto folder = folderParameter(req, res);
    if (!folder || refuseAppOwned(*folder, res)) return;
    if (!req.has_header("Content-Length") &&
        req.get_header_value("Transfer-Encoding").find("chunked") == std::string::npos)
      return fail(res, 411, "an upload needs a Content-Length or a chunked body");
    if (!req.has_param("extract"))
      return fail(res, 400, "Missing extraction flag from http request");
    if (req.get_param_value("extract") != "false")
      return fail(res, 400, "extraction of archives is not supported");
    std::error_code ec;
    if (!fs::is_directory(folder->path, ec))
      return fail(res, 404, "no such folder (uploads do not create folders)");
    if (!req.is_multipart_form_data()) return fail(res, 400, "expected a multipart/form-data body");

    std::lock_guard<std::mutex> lock(writeMutex);
    const std::uint64_t used = folderBytes(config.root / "LocalState");
    const std::uint64_t free = config.quotaBytes > used ? config.quotaBytes - used : 0;
    const std::uint64_t declared =
        std::strtoull(req.get_header_value("Content-Length").c_str(), nullptr, 10);
    if (declared > free)
      return failAndClose(
          res, 413,
          "the upload exceeds the storage quota (" + std::to_string(free) + " bytes free)");

    struct Part {
      fs::path temporary, target;
      std::ofstream out;
    };
    std::vector<std::unique_ptr<Part>> parts;
    std::string refused;
    int refusedStatus = 403;
    bool storageFull = false;  // the device's storage, not the quota
    std::uint64_t written = 0;
    bool overQuota = false;
    const bool complete = reader(
        [&](const httplib::MultipartFormData& header) {
          std::string why;
          const auto target =
              confineFile(config.root, req.get_param_value("path"), header.filename, why);
          if (!target || appOwned(*target)) {
            refused =
                "filename refused: " +
                (target ? std::string("status.json is the app's own; only it writes it") : why);
            refusedStatus = validUtf8(header.filename) ? 403 : 400;
            return false;
          }
          auto part = std::make_unique<Part>();
          part->target = target->path;
          part->temporary = config.uploadFolder / ("upload-" + randomHex(8));
          part->out.open(part->temporary, std::ios::binary | std::ios::trunc);
          if (!part->out) {
            storageFull = errno == ENOSPC || errno == EDQUOT;
            refused = "cannot store the upload";
            return false;
          }
          parts.push_back(std::move(part));
          return true;
        },
        [&](const char* data, std::size_t size) {
          if (parts.empty()) return false;
          written += size;
          if (written > free) {
            overQuota = true;
            return false;
          }
          parts.back()->out.write(data, std::streamsize(size));
          if (!parts.back()->out) storageFull = storageFull || errno == ENOSPC || errno == EDQUOT;
          return bool(parts.back()->out);
        });
    bool stored = complete && !parts.empty();
    for (auto& part : parts) {
      part->out.flush();
      if (!part->out) storageFull = storageFull || errno == ENOSPC || errno == EDQUOT;
      stored = stored && bool(part->out);
      part->out.close();
    }
    if (stored) {
      for (auto& part : parts) {
        fs::rename(part->temporary, part->target, ec);
        if (ec) stored = false;
      }
    }
    for (auto& part : parts) fs::remove(part->temporary, ec);
    if (!stored) {
      if (storageFull) return failAndClose(res, 507, "device storage full; nothing was stored");
      if (!refused.empty()) return failAndClose(res, refusedStatus, refused);
      if (overQuota)
        return failAndClose(
            res, 413,
            "the upload exceeds the storage quota (" + std::to_string(free) + " bytes free)");
      if (parts.empty() && complete) return failAndClose(res, 400, "the body holds no file");
      return failAndClose(res, 400, "the upload was incomplete; nothing was stored");
    }
    res.status = 200;
    if (config.onFilesChanged) config.onFilesChanged(folder->path);
  }

  void routes(httplib::Server& server, bool overHttps) {
    server.set_pre_routing_handler(
        [this, overHttps](const httplib::Request& req, httplib::Response& res) {
          return guard(req, res, overHttps);
        });
    server.Get("/api/app/packagemanager/packages",
               [this](const httplib::Request&, httplib::Response& res) { packages(res); });
    server.Get(
        "/api/filesystem/apps/knownfolders", [](const httplib::Request&, httplib::Response& res) {
          res.set_content(json{{"KnownFolders", {"LocalAppData"}}}.dump(), "application/json");
        });
    server.Get(
        "/api/filesystem/apps/files",
        [this](const httplib::Request& req, httplib::Response& res) { listFiles(req, res); });
    server.Get(kFilesPattern,
               [this](const httplib::Request& req, httplib::Response& res) { download(req, res); });
    server.Delete(kFilesPattern, [this](const httplib::Request& req, httplib::Response& res) {
      remove(req, res);
    });
    // A content-reader handler, so that a POST without a body (curl -X POST, which sends no
    // Content-Length) is answered rather than refused for its missing length.
    server.Post("/api/filesystem/apps/rename",
                [this](const httplib::Request& req, httplib::Response& res,
                       const httplib::ContentReader&) { rename(req, res); });
    server.Post(kFilesPattern,
                [this](const httplib::Request& req, httplib::Response& res,
                       const httplib::ContentReader& reader) { upload(req, res, reader); });
    // An exception in a handler is answered without its text (which may name device paths).
    server.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, const std::exception_ptr&) {
          fail(res, 500, "the request could not be handled");
        });
    server.set_payload_max_length(std::size_t(config.quotaBytes) + (1u << 20));
    // Enough workers that connections left idle or fed slowly (each holds one until its read
    // times out) leave room for everyone else, and a read timeout short enough to free them.
    server.new_task_queue = [] { return new httplib::ThreadPool(kWorkers); };
    server.set_read_timeout(kReadTimeoutSeconds, 0);
    server.set_keep_alive_timeout(kReadTimeoutSeconds);
    server.set_write_timeout(30, 0);
  }

  int start(httplib::Server& server, const std::string& host, int port) {
    // httplib's own options (SO_REUSEADDR), and the listening socket kept to deepen its queue.
    socket_t listening = -1;
    server.set_socket_options([&listening](socket_t sock) {
      const int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
      listening = sock;
    });
    const int bound = port == 0                         ? server.bind_to_any_port(host)
                      : server.bind_to_port(host, port) ? port
                                                        : -1;
    if (bound <= 0)
      throw Error(ErrorCode::InvalidArgument, "",
                  "cannot listen on " + host + ":" + std::to_string(port));
    if (listening >= 0) ::listen(listening, kListenBacklog);  // again: Linux takes the new size
    threads.emplace_back([&server] { server.listen_after_bind(); });
    return bound;
  }
};

PortalServer::PortalServer(PortalConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {
  std::error_code ec;
  fs::create_directories(impl_->config.root / "LocalState", ec);
  fs::create_directories(impl_->config.uploadFolder, ec);
  if (ec) throw Error(ErrorCode::WriteFailed, impl_->config.uploadFolder.string(), ec.message());
}

PortalServer::~PortalServer() {
  stop();
}

int PortalServer::startHttps(const std::string& host, int port,
                             const DeviceCertificate& certificate) {
  impl_->https = std::make_unique<httplib::SSLServer>(certificate.certificatePem.c_str(),
                                                      certificate.privateKeyPem.c_str());
  if (!impl_->https->is_valid())
    throw Error(ErrorCode::Corrupt, certificate.certificatePem.string(),
                "the certificate or its key cannot be used for TLS");
  impl_->routes(*impl_->https, true);
  return impl_->start(*impl_->https, host, port);
}

int PortalServer::startHttp(int port) {
  impl_->http = std::make_unique<httplib::Server>();
  impl_->routes(*impl_->http, false);
  return impl_->start(*impl_->http, "127.0.0.1", port);
}

void PortalServer::stop() {
  if (impl_->https) impl_->https->stop();
  if (impl_->http) impl_->http->stop();
  for (std::thread& t : impl_->threads)
    if (t.joinable()) t.join();
  impl_->threads.clear();
}

}  // namespace plumb::service
