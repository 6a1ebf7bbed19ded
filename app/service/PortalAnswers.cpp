#include "service/PortalAnswers.h"

#include <openssl/rand.h>

#include <nlohmann/json.hpp>
#include <vector>

namespace plumb::service {
namespace {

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

}  // namespace

void fail(HttpResponse& res, int status, const std::string& reason) {
  res.status = status;
  res.contentType = "application/json";
  // A reason may quote what the client sent, which need not be UTF-8: such bytes are shown as
  // U+FFFD rather than thrown about.
  const nlohmann::json body = {
      {"Code", status}, {"CodeText", statusText(status)}, {"Reason", reason}, {"Success", false}};
  res.body = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

HttpResponse refusalAndClose(int status, const std::string& reason) {
  HttpResponse res;
  fail(res, status, reason);
  res.closeConnection = true;
  return res;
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

}  // namespace plumb::service
