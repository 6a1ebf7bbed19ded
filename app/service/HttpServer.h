#pragma once
// An HTTP/1.1 server for the emulated Device Portal, with the limits a service on a hostile
// network needs. libmicrohttpd (and its GnuTLS) stay behind this header.
//
// Connections are served by a few threads with non-blocking I/O (epoll), so a connection left
// idle or fed a byte at a time holds no thread. On top of that:
// - at most `connectionsPerClient` connections from one address, and `connections` in all
//   (more are closed as they arrive);
// - a request's line and headers must arrive within `headerDeadlineSeconds` of the connection
//   (or of the previous answer on it), however slowly they trickle; the connection is
//   closed otherwise;
// - they may hold at most `headerBytes` and `headerCount` headers (431 beyond);
// - a connection that neither sends nor takes a byte for `idleSeconds` is closed.
//
// A handler answers once a request's headers are in: at once, or by handing back a reader for
// the body. An answer that does not take the body is given once the body has been read and
// discarded, up to `drainBytes` (closing a connection on unread bytes resets it, and a TLS
// client then often loses the answer); a client that waits for "100 Continue" is answered at
// once and never sends the body. A reader that refuses part way has its refusal answered in
// the same way, once the rest of the body is discarded; beyond `drainBytes` the connection is
// closed unanswered (libmicrohttpd 0.9.75 cannot answer mid-body). Such answers end their
// connection.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace plumb::service {

using HttpFields = std::vector<std::pair<std::string, std::string>>;

struct HttpRequest {
  std::string method;
  std::string path;    ///< Percent-decoded, without the query.
  HttpFields query;    ///< Decoded, in order.
  HttpFields headers;  ///< As sent.
  std::string remoteAddress;
  bool overHttps = false;

  bool hasParam(const std::string& name) const;
  /// The first value of `name` ("" when absent).
  std::string param(const std::string& name) const;
  bool hasHeader(const std::string& name) const;  ///< Case-insensitive.
  std::string header(const std::string& name) const;
  /// Whether the body comes in chunks (Transfer-Encoding names "chunked").
  bool chunked() const;
  /// The length its Content-Length declares (0 when it declares none).
  std::uint64_t declaredLength() const;
};

struct HttpResponse {
  int status = 200;
  HttpFields headers;
  std::string contentType;
  std::string body;
  int file = -1;  ///< An open file to send instead of `body`; the server closes it.
  std::uint64_t fileSize = 0;
  bool closeConnection = false;

  void setHeader(const std::string& name, const std::string& value);
};

/// Takes a request's body as it arrives.
class HttpBodyReader {
 public:
  virtual ~HttpBodyReader() = default;
  /// The next bytes; false refuses the rest (then `finish(false)` gives the answer).
  virtual bool consume(const char* data, std::size_t size) = 0;
  /// The answer: with `complete`, after the whole body; otherwise after a refusal.
  virtual HttpResponse finish(bool complete) = 0;
};

struct HttpAnswer {
  HttpResponse response;  ///< Sent at once when there is no `body` reader.
  std::unique_ptr<HttpBodyReader> body;
};

/// Called once a request's headers are in, from one of the server's threads (several may run
/// at once). Exceptions are answered 500 without their text.
using HttpHandler = std::function<HttpAnswer(const HttpRequest&)>;

struct HttpLimits {
  unsigned threads = 4;
  unsigned connections = 1024;
  unsigned connectionsPerClient = 32;
  std::size_t headerBytes = 16 << 10;
  std::size_t headerCount = 100;
  double headerDeadlineSeconds = 10;
  unsigned idleSeconds = 10;
  std::uint64_t drainBytes = 64 << 20;
};

struct TlsIdentity {
  std::string certificatePem;
  std::string privateKeyPem;
};

class HttpServer {
 public:
  explicit HttpServer(HttpHandler handler, HttpLimits limits = {});
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Serves on host:port (an IPv4 or IPv6 address; port 0: any free one), over TLS when `tls`
  /// is given; returns the port. Throws plumb::Error(InvalidArgument) when it cannot.
  int start(const std::string& host, int port, const TlsIdentity* tls);
  /// Stops serving and waits for the server's threads.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plumb::service
