#include "headset/capture/RecordingText.h"

#include <charconv>
#include <filesystem>

#include "headset/capture/ByteSource.h"

namespace plumb::recording {

std::string joinPath(const std::string& folder, const char* name) {
  return (std::filesystem::path(folder) / name).string();
}

std::string readWholeFile(const std::string& path) {
  const FileByteSource file(path);
  return file.read(0, std::size_t(file.size()));
}

namespace {

bool isSeparator(char c) {
  return c == ',' || c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

}  // namespace

std::vector<std::string_view> tokens(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && isSeparator(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !isSeparator(text[i])) ++i;
    if (i > start) out.push_back(text.substr(start, i - start));
  }
  return out;
}

bool parseDouble(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool parseUint64(std::string_view token, std::uint64_t& value) {
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return !token.empty() && result.ec == std::errc() && result.ptr == end;
}

std::string shown(std::string_view token) {
  std::string s(token.substr(0, 40));
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  }
  return "'" + s + (token.size() > 40 ? "...'" : "'");
}

void appendNumber(std::string& out, double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

bool matrixFromTokens(const std::vector<std::string_view>& t, std::size_t first, Eigen::Matrix4d& m,
                      std::string& problem) {
  for (int i = 0; i < 16; ++i) {
    double v = 0.0;
    if (!parseDouble(t[first + std::size_t(i)], v)) {
      problem = shown(t[first + std::size_t(i)]) + " is not a number";
      return false;
    }
    m(i / 4, i % 4) = v;
  }
  return true;
}

void appendMatrix(std::string& out, const Eigen::Matrix4d& m) {
  for (int i = 0; i < 16; ++i) {
    if (i > 0) out += ',';
    appendNumber(out, m(i / 4, i % 4));
  }
}

}  // namespace plumb::recording
