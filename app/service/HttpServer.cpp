#include "service/HttpServer.h"

#include <arpa/inet.h>
#include <microhttpd.h>
#include <netdb.h>
#include <strings.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>
#include <vector>

#include "headset/common/Error.h"

namespace plumb::service {

namespace {

// The first field called `name` in `fields` (names compared ignoring case with `anyCase`), or
// null.
const std::string* fieldValue(const HttpFields& fields, const std::string& name, bool anyCase) {
  for (const auto& [key, value] : fields)
    if (anyCase ? strcasecmp(key.c_str(), name.c_str()) == 0 : key == name) return &value;
  return nullptr;
}

}  // namespace

bool HttpRequest::hasParam(const std::string& name) const {
  return fieldValue(query, name, false) != nullptr;
}

std::string HttpRequest::param(const std::string& name) const {
  const std::string* value = fieldValue(query, name, false);
  return value ? *value : std::string();
}

bool HttpRequest::hasHeader(const std::string& name) const {
  return fieldValue(headers, name, true) != nullptr;
}

std::string HttpRequest::header(const std::string& name) const {
  const std::string* value = fieldValue(headers, name, true);
  return value ? *value : std::string();
}

bool HttpRequest::chunked() const {
  return header("Transfer-Encoding").find("chunked") != std::string::npos;
}

std::uint64_t HttpRequest::declaredLength() const {
  return std::strtoull(header("Content-Length").c_str(), nullptr, 10);
}

void HttpResponse::setHeader(const std::string& name, const std::string& value) {
  for (auto& [key, old] : headers)
    if (strcasecmp(key.c_str(), name.c_str()) == 0) {
      old = value;
      return;
    }
  headers.emplace_back(name, value);
}

namespace {

using Clock = std::chrono::steady_clock;

// One request's progress through the access handler's calls.
struct RequestState {
  std::unique_ptr<HttpBodyReader> body;
  std::optional<HttpResponse> refusal;  ///< Answered once the rest of the body is discarded.
  std::uint64_t drained = 0;
};

// A connection watched for the header deadline.
struct Watched {
  int fd = -1;
  Clock::time_point since;  ///< Connected, or last answered.
  bool inRequest = false;   ///< Headers in, request being served.
  bool cut = false;
};

// What a request's query and headers hold, from libmicrohttpd's tables.
struct Fields {
  HttpFields* into = nullptr;
  std::size_t bytes = 0;
  bool nul = false;  // a value (or name) that holds a NUL byte
};

MHD_Result collect(void* cls, MHD_ValueKind, const char* key, size_t keySize, const char* value,
                   size_t valueSize) {
  auto* fields = static_cast<Fields*>(cls);
  const std::string name(key ? key : "", key ? keySize : 0);
  const std::string text(value ? value : "", value ? valueSize : 0);
  if (std::strlen(name.c_str()) != name.size() || std::strlen(text.c_str()) != text.size())
    fields->nul = true;
  fields->bytes += name.size() + text.size() + 4;
  fields->into->emplace_back(name, text);
  return MHD_YES;
}

std::string addressText(const sockaddr* address) {
  char text[INET6_ADDRSTRLEN] = {};
  if (address == nullptr) return {};
  if (address->sa_family == AF_INET)
    inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(address)->sin_addr, text, sizeof text);
  else if (address->sa_family == AF_INET6)
    inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6*>(address)->sin6_addr, text,
              sizeof text);
  return text;
}

HttpResponse plainError(int status, const std::string& reason) {
  HttpResponse response;
  response.status = status;
  response.contentType = "text/plain";
  response.body = reason + "\n";
  response.closeConnection = true;
  return response;
}

MHD_Result queue(MHD_Connection* connection, HttpResponse response) {
  MHD_Response* out = nullptr;
  if (response.file >= 0) {
    out = MHD_create_response_from_fd64(response.fileSize, response.file);
    if (out == nullptr) close(response.file);
  } else {
    out = MHD_create_response_from_buffer(response.body.size(), response.body.data(),
                                          MHD_RESPMEM_MUST_COPY);
  }
  if (out == nullptr) return MHD_NO;
  for (const auto& [name, value] : response.headers)
    MHD_add_response_header(out, name.c_str(), value.c_str());
  if (!response.contentType.empty())
    MHD_add_response_header(out, MHD_HTTP_HEADER_CONTENT_TYPE, response.contentType.c_str());
  if (response.closeConnection) MHD_add_response_header(out, MHD_HTTP_HEADER_CONNECTION, "close");
  const MHD_Result queued = MHD_queue_response(connection, unsigned(response.status), out);
  MHD_destroy_response(out);
  return queued;
}

}  // namespace

struct HttpServer::Impl {
  HttpHandler handler;
  HttpLimits limits;
  bool overHttps = false;
  TlsIdentity tls;  // kept alive while the daemon runs (it reads them in place)
  MHD_Daemon* daemon = nullptr;

  std::mutex watchMutex;
  std::condition_variable wake;
  bool stopping = false;
  std::unordered_map<MHD_Connection*, Watched> watched;
  std::thread sweeper;

  // --- the header deadline ----------------------------------------------------------------

  void connectionEvent(MHD_Connection* connection, MHD_ConnectionNotificationCode code) {
    std::lock_guard<std::mutex> lock(watchMutex);
    if (code == MHD_CONNECTION_NOTIFY_CLOSED) {  // before libmicrohttpd closes the socket
      watched.erase(connection);
      return;
    }
    const MHD_ConnectionInfo* info =
        MHD_get_connection_info(connection, MHD_CONNECTION_INFO_CONNECTION_FD);
    watched[connection] = Watched{info ? info->connect_fd : -1, Clock::now()};
  }

  void markInRequest(MHD_Connection* connection, bool inRequest) {
    std::lock_guard<std::mutex> lock(watchMutex);
    const auto it = watched.find(connection);
    if (it == watched.end()) return;
    it->second.inRequest = inRequest;
    it->second.since = Clock::now();
  }

  // Ends connections whose headers are late: a shutdown wakes libmicrohttpd's poll, and it
  // closes them as a client that went away.
  void sweep() {
    const auto deadline = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(limits.headerDeadlineSeconds));
    std::unique_lock<std::mutex> lock(watchMutex);
    while (!stopping) {
      wake.wait_for(lock, std::chrono::milliseconds(250));
      const auto now = Clock::now();
      for (auto& [connection, w] : watched) {
        if (w.inRequest || w.cut || w.fd < 0 || now - w.since < deadline) continue;
        shutdown(w.fd, SHUT_RDWR);
        w.cut = true;
      }
    }
  }

  // --- requests ---------------------------------------------------------------------------

  // The request as the handler sees it; nullopt (and `refusal`) when its headers break a limit.
  std::optional<HttpRequest> request(MHD_Connection* connection, const char* url,
                                     const char* method, HttpResponse& refusal) const {
    HttpRequest req;
    req.method = method;
    req.path = url;
    req.overHttps = overHttps;
    const MHD_ConnectionInfo* info =
        MHD_get_connection_info(connection, MHD_CONNECTION_INFO_CLIENT_ADDRESS);
    req.remoteAddress = addressText(info ? info->client_addr : nullptr);
    Fields headers{&req.headers}, query{&req.query};
    MHD_get_connection_values_n(connection, MHD_HEADER_KIND, collect, &headers);
    MHD_get_connection_values_n(connection, MHD_GET_ARGUMENT_KIND, collect, &query);
    if (req.headers.size() > limits.headerCount ||
        headers.bytes + query.bytes + req.path.size() > limits.headerBytes) {
      refusal = plainError(431, "request header fields too large");
      return std::nullopt;
    }
    if (headers.nul || query.nul || std::strlen(url) != req.path.size()) {
      refusal = plainError(400, "the request holds a NUL byte");
      return std::nullopt;
    }
    return req;
  }

  MHD_Result first(MHD_Connection* connection, const char* url, const char* method,
                   RequestState& state) {
    markInRequest(connection, true);
    HttpResponse refusal;
    const std::optional<HttpRequest> req = request(connection, url, method, refusal);
    if (!req) return queue(connection, refusal);
    HttpAnswer answer;
    try {
      answer = handler(*req);
    } catch (...) {
      return queue(connection, plainError(500, "the request could not be handled"));
    }
    if (!answer.body) return answerBeforeBody(connection, *req, std::move(answer.response), state);
    state.body = std::move(answer.body);
    return MHD_YES;  // libmicrohttpd sends "100 Continue" when the client waits for it
  }

  // An answer that does not take the body. Closing a connection with unread bytes resets it,
  // and over TLS the client often loses the answer to that reset: so a body that follows is
  // read and discarded first, up to `drainBytes`. A client that waits for "100 Continue"
  // sends none, and a larger body is answered at once.
  MHD_Result answerBeforeBody(MHD_Connection* connection, const HttpRequest& req,
                              HttpResponse response, RequestState& state) const {
    const bool chunked = req.chunked();
    const std::uint64_t declared = req.declaredLength();
    const bool waits = strcasecmp(req.header("Expect").c_str(), "100-continue") == 0;
    if ((!chunked && declared == 0) || waits || declared > limits.drainBytes)
      return queue(connection, std::move(response));
    response.closeConnection = true;
    state.refusal = std::move(response);
    return MHD_YES;
  }

  MHD_Result more(const char* data, std::size_t size, RequestState& state) {
    if (state.refusal) {
      state.drained += size;
      return state.drained > limits.drainBytes ? MHD_NO : MHD_YES;
    }
    try {
      if (state.body->consume(data, size)) return MHD_YES;
      state.refusal = state.body->finish(false);
    } catch (...) {
      state.refusal = plainError(500, "the request could not be handled");
    }
    state.refusal->closeConnection = true;
    return MHD_YES;
  }

  MHD_Result last(MHD_Connection* connection, RequestState& state) {
    if (state.refusal) return queue(connection, std::move(*state.refusal));
    if (!state.body) return MHD_NO;
    try {
      return queue(connection, state.body->finish(true));
    } catch (...) {
      return queue(connection, plainError(500, "the request could not be handled"));
    }
  }

  static MHD_Result access(void* cls, MHD_Connection* connection, const char* url,
                           const char* method, const char*, const char* data, size_t* size,
                           void** context) {
    auto* self = static_cast<Impl*>(cls);
    if (*context == nullptr) {
      auto* state = new RequestState;
      *context = state;
      return self->first(connection, url, method, *state);
    }
    auto& state = *static_cast<RequestState*>(*context);
    if (*size > 0) {
      const MHD_Result go = self->more(data, *size, state);
      *size = 0;
      return go;
    }
    return self->last(connection, state);
  }

  static void completed(void* cls, MHD_Connection* connection, void** context,
                        MHD_RequestTerminationCode) {
    delete static_cast<RequestState*>(*context);  // a reader's destructor drops what it held
    *context = nullptr;
    static_cast<Impl*>(cls)->markInRequest(connection, false);
  }

  static void notify(void* cls, MHD_Connection* connection, void**,
                     MHD_ConnectionNotificationCode code) {
    static_cast<Impl*>(cls)->connectionEvent(connection, code);
  }
};

HttpServer::HttpServer(HttpHandler handler, HttpLimits limits) : impl_(std::make_unique<Impl>()) {
  impl_->handler = std::move(handler);
  impl_->limits = limits;
}

HttpServer::~HttpServer() {
  stop();
}

int HttpServer::start(const std::string& host, int port, const TlsIdentity* tls) {
  addrinfo hints{}, *found = nullptr;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || !found)
    throw Error(ErrorCode::InvalidArgument, "", "cannot listen on " + host + ": no such address");
  sockaddr_storage address{};
  std::memcpy(&address, found->ai_addr, found->ai_addrlen);
  freeaddrinfo(found);

  Impl& d = *impl_;
  d.overHttps = tls != nullptr;
  unsigned flags = MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_EPOLL;
  if (address.ss_family == AF_INET6) flags |= MHD_USE_IPv6;
  if (tls) {
    flags |= MHD_USE_TLS;
    d.tls = *tls;
  }
  const std::size_t pool = std::max<std::size_t>(64 << 10, d.limits.headerBytes * 2);
  const auto number = [](MHD_OPTION option, std::intptr_t value) {
    return MHD_OptionItem{option, value, nullptr};
  };
  const auto pointer = [](MHD_OPTION option, std::intptr_t value, void* what) {
    return MHD_OptionItem{option, value, what};
  };
  std::vector<MHD_OptionItem> options = {
      pointer(MHD_OPTION_SOCK_ADDR, 0, &address),
      pointer(MHD_OPTION_NOTIFY_COMPLETED, reinterpret_cast<std::intptr_t>(&Impl::completed), &d),
      pointer(MHD_OPTION_NOTIFY_CONNECTION, reinterpret_cast<std::intptr_t>(&Impl::notify), &d),
      number(MHD_OPTION_CONNECTION_LIMIT, d.limits.connections),
      number(MHD_OPTION_PER_IP_CONNECTION_LIMIT, d.limits.connectionsPerClient),
      number(MHD_OPTION_CONNECTION_TIMEOUT, d.limits.idleSeconds),
      number(MHD_OPTION_CONNECTION_MEMORY_LIMIT, std::intptr_t(pool)),
      number(MHD_OPTION_LISTEN_BACKLOG_SIZE, 1024),
      number(MHD_OPTION_LISTENING_ADDRESS_REUSE, 1)};
  if (d.limits.threads > 1)
    options.push_back(number(MHD_OPTION_THREAD_POOL_SIZE, d.limits.threads));
  if (tls) {
    options.push_back(pointer(MHD_OPTION_HTTPS_MEM_CERT, 0, d.tls.certificatePem.data()));
    options.push_back(pointer(MHD_OPTION_HTTPS_MEM_KEY, 0, d.tls.privateKeyPem.data()));
  }
  options.push_back(number(MHD_OPTION_END, 0));
  d.daemon = MHD_start_daemon(flags, std::uint16_t(port), nullptr, nullptr, &Impl::access, &d,
                              MHD_OPTION_ARRAY, options.data(), MHD_OPTION_END);
  if (d.daemon == nullptr)
    throw Error(ErrorCode::InvalidArgument, "",
                "cannot listen on " + host + ":" + std::to_string(port) +
                    (tls ? " (or the certificate cannot be used for TLS)" : ""));
  d.stopping = false;
  d.sweeper = std::thread([&d] { d.sweep(); });
  const MHD_DaemonInfo* info = MHD_get_daemon_info(d.daemon, MHD_DAEMON_INFO_BIND_PORT);
  return info ? int(info->port) : port;
}

void HttpServer::stop() {
  Impl& d = *impl_;
  {
    std::lock_guard<std::mutex> lock(d.watchMutex);
    d.stopping = true;
  }
  d.wake.notify_all();
  if (d.sweeper.joinable()) d.sweeper.join();
  if (d.daemon) MHD_stop_daemon(d.daemon);
  d.daemon = nullptr;
}

}  // namespace plumb::service
