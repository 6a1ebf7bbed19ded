#include "service/MultipartReader.h"

#include <strings.h>

#include <cctype>
#include <utility>

namespace plumb::service {
namespace {

constexpr std::size_t kMaxBoundary = 70;  // RFC 2046
constexpr std::size_t kMaxPadding = 64;   // blanks after a delimiter, before its CRLF

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

bool startsWithNoCase(const std::string& text, const char* prefix) {
  const std::size_t n = std::char_traits<char>::length(prefix);
  return text.size() >= n && strncasecmp(text.c_str(), prefix, n) == 0;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// RFC 5987: "UTF-8''%e2%82%ac.txt" -> the bytes; "" when it is not in that form.
std::string extendedValue(const std::string& value) {
  if (!startsWithNoCase(value, "UTF-8''")) return {};
  std::string out;
  for (std::size_t i = 7; i < value.size(); ++i) {
    if (value[i] != '%') {
      out += value[i];
      continue;
    }
    if (i + 2 >= value.size() || hexValue(value[i + 1]) < 0 || hexValue(value[i + 2]) < 0)
      return {};
    out += char(hexValue(value[i + 1]) * 16 + hexValue(value[i + 2]));
    i += 2;
  }
  return out;
}

// The parameters of a Content-Disposition value: name and filename.
void readDisposition(const std::string& value, MultipartPart& part) {
  std::string extendedName;
  std::size_t at = value.find(';');
  while (at != std::string::npos && at < value.size()) {
    ++at;
    const std::size_t equals = value.find('=', at);
    if (equals == std::string::npos) break;
    const std::string key = trimmed(value.substr(at, equals - at));
    std::size_t begin = value.find_first_not_of(" \t", equals + 1);
    std::string parameter;
    if (begin != std::string::npos && value[begin] == '"') {
      const std::size_t end = value.find('"', begin + 1);
      parameter = value.substr(begin + 1, end == std::string::npos ? end : end - begin - 1);
      at = end == std::string::npos ? end : value.find(';', end);
    } else {
      at = value.find(';', equals);
      parameter = trimmed(value.substr(equals + 1, at == std::string::npos ? at : at - equals - 1));
    }
    if (strcasecmp(key.c_str(), "name") == 0) part.name = parameter;
    if (strcasecmp(key.c_str(), "filename") == 0) part.filename = parameter;
    if (strcasecmp(key.c_str(), "filename*") == 0) extendedName = extendedValue(parameter);
  }
  if (!extendedName.empty()) part.filename = extendedName;
}

}  // namespace

MultipartReader::MultipartReader(std::string boundary,
                                 std::function<bool(const MultipartPart&)> onPart,
                                 std::function<bool(const char*, std::size_t)> onData)
    : delimiter_("\r\n--" + std::move(boundary)),
      onPart_(std::move(onPart)),
      onData_(std::move(onData)) {}

std::string MultipartReader::boundaryOf(const std::string& contentType) {
  if (!startsWithNoCase(trimmed(contentType), "multipart/form-data")) return {};
  std::size_t at = 0;
  while ((at = contentType.find(';', at)) != std::string::npos) {
    ++at;
    const std::size_t equals = contentType.find('=', at);
    if (equals == std::string::npos) return {};
    if (strcasecmp(trimmed(contentType.substr(at, equals - at)).c_str(), "boundary") != 0) continue;
    std::string value =
        trimmed(contentType.substr(equals + 1, contentType.find(';', equals) - equals - 1));
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
      value = value.substr(1, value.size() - 2);
    if (value.empty() || value.size() > kMaxBoundary) return {};
    return value;
  }
  return {};
}

bool MultipartReader::fail(const std::string& why) {
  state_ = State::Failed;
  error_ = why;
  pending_.clear();
  return false;
}

bool MultipartReader::consume(const char* data, std::size_t size) {
  if (state_ == State::Failed) return false;
  if (state_ == State::Done) return true;  // the epilogue, ignored
  pending_.append(data, size);
  while (step()) {
  }
  return state_ != State::Failed;
}

bool MultipartReader::step() {
  switch (state_) {
    case State::Preamble:
      return preamble();
    case State::AfterDelimiter:
      return afterDelimiter();
    case State::Headers:
      return headers();
    case State::Content:
      return content();
    case State::Done:
      pending_.clear();
      return false;
    case State::Failed:
      return false;
  }
  return false;
}

bool MultipartReader::preamble() {
  const std::size_t at = pending_.find(delimiter_);
  if (at == std::string::npos) {
    if (pending_.size() >= delimiter_.size())
      pending_.erase(0, pending_.size() - (delimiter_.size() - 1));
    return false;
  }
  pending_.erase(0, at + delimiter_.size());
  state_ = State::AfterDelimiter;
  return true;
}

bool MultipartReader::afterDelimiter() {
  if (pending_.size() >= 2 && pending_.compare(0, 2, "--") == 0) {
    state_ = State::Done;
    pending_.clear();
    return false;
  }
  const std::size_t blanks = pending_.find_first_not_of(" \t");
  if (blanks == std::string::npos || pending_.size() < blanks + 2) {
    if (pending_.size() > kMaxPadding) return fail("a boundary is followed by too many blanks");
    return false;
  }
  if (pending_.compare(blanks, 2, "\r\n") != 0)
    return fail("a boundary is not followed by a line end");
  pending_.erase(0, blanks + 2);
  state_ = State::Headers;
  return true;
}

bool MultipartReader::headers() {
  std::size_t end = pending_.compare(0, 2, "\r\n") == 0 ? 0 : pending_.find("\r\n\r\n");
  if (end == std::string::npos) {
    if (pending_.size() > kMaxPartHeaderBytes) return fail("a part's headers are too long");
    return false;
  }
  if (end > kMaxPartHeaderBytes) return fail("a part's headers are too long");
  MultipartPart part;
  std::size_t line = 0;
  while (line < end) {
    const std::size_t next = std::min(pending_.find("\r\n", line), end);
    const std::string text = pending_.substr(line, next - line);
    if (startsWithNoCase(text, "Content-Disposition:")) readDisposition(text.substr(20), part);
    line = next + 2;
  }
  pending_.erase(0, end == 0 ? 2 : end + 4);
  ++parts_;
  state_ = State::Content;
  if (!onPart_(part)) return fail("");
  return true;
}

bool MultipartReader::content() {
  const std::size_t at = pending_.find(delimiter_);
  const std::size_t keep = delimiter_.size() - 1;
  if (at == std::string::npos) {
    if (pending_.size() <= keep) return false;
    const std::size_t ready = pending_.size() - keep;
    if (!onData_(pending_.data(), ready)) return fail("");
    pending_.erase(0, ready);
    return false;
  }
  if (at > 0 && !onData_(pending_.data(), at)) return fail("");
  pending_.erase(0, at + delimiter_.size());
  state_ = State::AfterDelimiter;
  return true;
}

}  // namespace plumb::service
