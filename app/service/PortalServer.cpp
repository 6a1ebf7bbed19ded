#include "service/PortalServer.h"

#include <fcntl.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "headset/common/Error.h"
#include "service/HttpServer.h"
#include "service/LocalStatePath.h"
#include "service/LoginThrottle.h"
#include "service/PortalAnswers.h"
#include "service/PortalUpload.h"

namespace plumb::service {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr const char* kFilesPattern = "/api/filesystem/apps/file";

std::string cookieValue(const HttpRequest& req, const std::string& name) {
  const std::string cookies = req.header("Cookie");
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

void jsonAnswer(HttpResponse& res, const json& body) {
  res.contentType = "application/json";
  res.body = body.dump(-1, ' ', false, json::error_handler_t::replace);
}

// Bytes free on the disk that holds `folder` (the most when it cannot be told).
std::uint64_t diskFreeBytes(const fs::path& folder) {
  struct statvfs st {};
  if (statvfs(folder.c_str(), &st) != 0) return UINT64_MAX;
  return std::uint64_t(st.f_bavail) * st.f_frsize;
}

// The origin ("http://host:port") a Referer names, or the Origin header itself.
std::string originOf(const HttpRequest& req) {
  if (req.hasHeader("Origin")) return req.header("Origin");
  std::string referer = req.header("Referer");
  const std::size_t scheme = referer.find("://");
  if (scheme == std::string::npos) return referer;
  return referer.substr(0, referer.find('/', scheme + 3));
}

// Whether every query parameter (name and value) is UTF-8, as the file names they carry must be.
bool utf8Parameters(const HttpRequest& req) {
  if (!validUtf8(req.path)) return false;
  return std::all_of(req.query.begin(), req.query.end(),
                     [](const auto& p) { return validUtf8(p.first) && validUtf8(p.second); });
}

}  // namespace

struct PortalServer::Impl {
  PortalConfig config;
  std::unique_ptr<HttpServer> https;
  std::unique_ptr<HttpServer> http;

  LoginThrottle throttle;
  std::mutex csrfMutex;
  std::map<std::string, Clock::time_point> csrfTokens;  ///< Issued by this run.
  std::mutex writeMutex;  ///< One change to LocalState's names at a time.
  UploadQuota quota;

  explicit Impl(PortalConfig c)
      : config(std::move(c)),
        throttle({config.freeFailures, config.firstDelaySeconds, config.maxDelaySeconds,
                  config.maxUserDelaySeconds}),
        quota(config.root / "LocalState", config.quotaBytes) {}

  // --- security -------------------------------------------------------------------------

  enum class Login { Ok, Missing, Wrong, Throttled };

  /// Whether the request's credentials are right; `retryAfter` the seconds to wait when the
  /// attempt came inside its back-off window (then the password is not even checked).
  Login login(const HttpRequest& req, int& retryAfter) {
    // A request without credentials is how every browser starts (it asks after the 401); only
    // wrong credentials count as a failed attempt.
    if (!req.hasHeader("Authorization")) return Login::Missing;
    const std::string credentials = basicCredentials(req.header("Authorization"));
    const std::string user = credentials.substr(0, credentials.find(':'));
    const auto now = LoginThrottle::Clock::now();
    if (const double wait = throttle.waitSeconds(req.remoteAddress, user, now); wait > 0) {
      retryAfter = int(std::ceil(wait));
      return Login::Throttled;
    }
    if (equalInConstantTime(credentials, config.user + ":" + config.password)) {
      throttle.succeeded(req.remoteAddress);
      return Login::Ok;
    }
    throttle.failed(req.remoteAddress, user, now);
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

  /// Whether the request may go on; otherwise `res` is its refusal. (It may also give `res`
  /// a CSRF cookie.)
  bool guard(const HttpRequest& req, HttpResponse& res) {
    const bool hasBody = req.method != "GET" && req.method != "HEAD";
    int retryAfter = 0;
    const Login who = login(req, retryAfter);
    if (who == Login::Throttled) {
      res.setHeader("Retry-After", std::to_string(retryAfter));
      fail(res, 429, "too many failed logins; try again in " + std::to_string(retryAfter) + " s");
      return false;
    }
    if (who != Login::Ok) {
      res.setHeader("WWW-Authenticate", "Basic realm=\"Windows Device Portal\"");
      fail(res, 401, "authentication required");
      return false;
    }
    if (!utf8Parameters(req)) {
      fail(res, 400, "the request's parameters are not UTF-8");
      return false;
    }
    if (!req.overHttps) {
      // Plain HTTP has no CSRF token: a browser's cross-site request names its origin, and a
      // state change from another origin is refused. Scripted clients send none.
      const std::string origin = originOf(req);
      if (hasBody && !origin.empty() && origin != "http://" + req.header("Host")) {
        fail(res, 403, "a request from another site (" + origin + ") is refused");
        return false;
      }
      return true;
    }
    const std::string cookie = cookieValue(req, "CSRF-Token");
    if (!hasBody) {
      if (cookie.empty() || !knownCsrfToken(cookie))
        res.setHeader("Set-Cookie", "CSRF-Token=" + issueCsrfToken() + "; Path=/; Secure");
      return true;
    }
    const std::string header = req.header("X-CSRF-Token");
    if (header.empty() || !equalInConstantTime(header, cookie) || !knownCsrfToken(header)) {
      fail(res, 403, header.empty() ? "missing X-CSRF-Token header" : "stale or wrong CSRF token");
      return false;
    }
    return true;
  }

  // --- parameters -----------------------------------------------------------------------

  // The package and known folder every file request names; false (and an answer) when wrong.
  bool appFolderParameters(const HttpRequest& req, HttpResponse& res) {
    if (!req.hasParam("knownfolderid")) {
      fail(res, 400, "missing parameter knownfolderid");
      return false;
    }
    const std::string folder = req.param("knownfolderid");
    if (folder != "LocalAppData") {
      fail(res, 404, "known folder '" + folder + "' is not available");
      return false;
    }
    if (!req.hasParam("packagefullname")) {
      fail(res, 400, "packagefullname is required for LocalAppData");
      return false;
    }
    if (req.param("packagefullname") != config.packageFullName) {
      fail(res, 404, "package '" + req.param("packagefullname") + "' is not installed");
      return false;
    }
    return true;
  }

  std::optional<ConfinedPath> folderParameter(const HttpRequest& req, HttpResponse& res) {
    if (!appFolderParameters(req, res)) return std::nullopt;
    std::string why;
    auto folder = confineFolder(config.root, req.param("path"), why);
    if (!folder) fail(res, 403, "path refused: " + why);
    return folder;
  }

  std::optional<ConfinedPath> fileParameter(const HttpRequest& req, HttpResponse& res,
                                            const char* name = "filename") {
    if (!appFolderParameters(req, res)) return std::nullopt;
    if (!req.hasParam(name)) {
      fail(res, 400, std::string("missing parameter ") + name);
      return std::nullopt;
    }
    std::string why;
    auto file = confineFile(config.root, req.param("path"), req.param(name), why);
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

  bool refuseAppOwned(const ConfinedPath& target, HttpResponse& res) const {
    if (!appOwned(target)) return false;
    fail(res, 403, "\\LocalState\\active and status.json are the app's own; only it writes them");
    return true;
  }

  // --- answers --------------------------------------------------------------------------

  void packages(HttpResponse& res) const {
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
    jsonAnswer(res, json{{"InstalledPackages", json::array({package})}});
  }

  void listFiles(const HttpRequest& req, HttpResponse& res) {
    if (!appFolderParameters(req, res)) return;
    const std::string path = req.param("path");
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
      return jsonAnswer(res, json{{"Items", items}});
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
    jsonAnswer(res, json{{"Items", items}});
  }

  void download(const HttpRequest& req, HttpResponse& res) {
    const auto file = fileParameter(req, res);
    if (!file) return;
    const int fd = ::open(file->path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    struct stat st {};
    if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      if (fd >= 0) ::close(fd);
      return fail(res, 404, "no such file");
    }
    res.file = fd;
    res.fileSize = std::uint64_t(st.st_size);
    res.contentType = "application/octet-stream";
  }

  void remove(const HttpRequest& req, HttpResponse& res) {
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

  void rename(const HttpRequest& req, HttpResponse& res) {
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

  // Where a part named `filename` of an upload into `wdpPath` goes, or why it may not.
  UploadTarget uploadTarget(const std::string& wdpPath, const std::string& filename) const {
    UploadTarget target;
    std::string why;
    const auto file = confineFile(config.root, wdpPath, filename, why);
    if (file && !appOwned(*file)) {
      target.path = file->path;
      return target;
    }
    target.refusal = "filename refused: " +
                     (file ? std::string("status.json is the app's own; only it writes it") : why);
    target.status = validUtf8(filename) ? 403 : 400;
    return target;
  }

  /// An upload: refused at once when its request says enough to refuse it (then the answer
  /// ends the connection, its body unread), or a receiver for its body.
  HttpAnswer upload(const HttpRequest& req) {
    HttpAnswer answer;
    HttpResponse& res = answer.response;
    const auto folder = folderParameter(req, res);
    if (!folder || refuseAppOwned(*folder, res)) return answer;
    const bool chunked = req.chunked();
    if (!req.hasHeader("Content-Length") && !chunked) {
      fail(res, 411, "an upload needs a Content-Length or a chunked body");
      return answer;
    }
    if (!req.hasParam("extract")) {
      fail(res, 400, "Missing extraction flag from http request");
      return answer;
    }
    if (req.param("extract") != "false") {
      fail(res, 400, "extraction of archives is not supported");
      return answer;
    }
    std::error_code ec;
    if (!fs::is_directory(folder->path, ec)) {
      fail(res, 404, "no such folder (uploads do not create folders)");
      return answer;
    }
    UploadPlan plan;
    plan.boundary = MultipartReader::boundaryOf(req.header("Content-Type"));
    if (plan.boundary.empty()) {
      fail(res, 400, "expected a multipart/form-data body with a boundary");
      return answer;
    }
    const std::uint64_t declared = chunked ? 0 : req.declaredLength();
    if (declared > diskFreeBytes(config.uploadFolder)) {
      fail(res, 507, "device storage full; nothing was stored");
      return answer;
    }
    std::uint64_t free = 0;
    // A chunked body does not say how long it is (declared 0): it reserves all that is free.
    if (!quota.reserve(declared, plan.reservedBytes, free)) {
      fail(res, 413,
           "the upload exceeds the storage quota (" + std::to_string(free) + " bytes free)");
      return answer;
    }
    plan.limitBytes = plan.reservedBytes;
    plan.temporaryFolder = config.uploadFolder;
    const std::string wdpPath = req.param("path");
    plan.target = [this, wdpPath](const std::string& name) { return uploadTarget(wdpPath, name); };
    const fs::path changed = folder->path;
    plan.stored = [this, changed] {
      if (config.onFilesChanged) config.onFilesChanged(changed);
    };
    answer.body = std::make_unique<UploadReceiver>(std::move(plan), quota, writeMutex);
    return answer;
  }

  HttpAnswer handle(const HttpRequest& req) {
    HttpAnswer answer;
    HttpResponse& res = answer.response;
    if (!guard(req, res)) return answer;
    const std::string& path = req.path;
    const bool get = req.method == "GET" || req.method == "HEAD";
    if (get && path == "/api/app/packagemanager/packages") {
      packages(res);
    } else if (get && path == "/api/filesystem/apps/knownfolders") {
      jsonAnswer(res, json{{"KnownFolders", {"LocalAppData"}}});
    } else if (get && path == "/api/filesystem/apps/files") {
      listFiles(req, res);
    } else if (get && path == kFilesPattern) {
      download(req, res);
    } else if (req.method == "DELETE" && path == kFilesPattern) {
      remove(req, res);
    } else if (req.method == "POST" && path == "/api/filesystem/apps/rename") {
      rename(req, res);
    } else if (req.method == "POST" && path == kFilesPattern) {
      return upload(req);
    } else {
      fail(res, 404, "no such API: " + req.method + " " + path);
    }
    return answer;
  }

  std::unique_ptr<HttpServer> server() {
    return std::make_unique<HttpServer>([this](const HttpRequest& req) { return handle(req); });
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
  TlsIdentity tls;
  std::ifstream certificateIn(certificate.certificatePem), keyIn(certificate.privateKeyPem);
  tls.certificatePem.assign(std::istreambuf_iterator<char>(certificateIn), {});
  tls.privateKeyPem.assign(std::istreambuf_iterator<char>(keyIn), {});
  if (tls.certificatePem.empty() || tls.privateKeyPem.empty())
    throw Error(ErrorCode::Corrupt, certificate.certificatePem.string(),
                "the certificate or its key cannot be read");
  impl_->https = impl_->server();
  return impl_->https->start(host, port, &tls);
}

int PortalServer::startHttp(int port) {
  impl_->http = impl_->server();
  return impl_->http->start("127.0.0.1", port, nullptr);
}

void PortalServer::stop() {
  if (impl_->https) impl_->https->stop();
  if (impl_->http) impl_->http->stop();
}

}  // namespace plumb::service
