#pragma once
// How the emulated Device Portal answers a refusal, as the device does: a JSON body with the
// status and the reason.

#include <string>

#include "service/HttpServer.h"

namespace plumb::service {

/// `res` becomes the refusal `status` with `reason`.
void fail(HttpResponse& res, int status, const std::string& reason);
/// A refusal that also ends the connection (its body is not read to the end).
HttpResponse refusalAndClose(int status, const std::string& reason);
/// `bytes` random bytes (OpenSSL's generator) as lower-case hex.
std::string randomHex(std::size_t bytes);

}  // namespace plumb::service
