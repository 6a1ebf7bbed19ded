#include "headset/session/SessionLog.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "headset/common/Crc32.h"
#include "headset/common/Error.h"
#include "headset/common/UtcTime.h"

namespace plumb {
namespace {

constexpr char kMagic[4] = {'P', 'L', 'R', 'C'};
constexpr std::size_t kFrame = 12;
constexpr std::uint32_t kMaxRecord = 16u << 20;  ///< A larger size field is damage.

void putU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xFF));
}

std::uint32_t getU32(const unsigned char* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}

}  // namespace

std::string utcNow() {
  const auto now = std::chrono::system_clock::now();
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  char millis[8];
  std::snprintf(millis, sizeof millis, ".%03dZ", int(ms));
  return utcFormatted(std::chrono::system_clock::to_time_t(now), "%Y-%m-%dT%H:%M:%S") + millis;
}

SessionLogWriter::SessionLogWriter(const std::string& path) : path_(path) {
  // A log that is a link would have Plumb append wherever it points: refused.
  std::error_code ec;
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec)))
    throw Error(ErrorCode::WriteFailed, path,
                "is a link; Plumb appends only to a session's own log file");
  file_ = std::fopen(path.c_str(), "ab");
  if (file_ == nullptr)
    throw Error(ErrorCode::WriteFailed, path, std::string("cannot open: ") + std::strerror(errno));
}

SessionLogWriter::~SessionLogWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void SessionLogWriter::append(nlohmann::json record) {
  if (!record.is_object() || !record.contains("type") || !record["type"].is_string())
    throw Error(ErrorCode::InvalidArgument, path_, "a log record needs a string \"type\"");
  if (!record.contains("time")) record["time"] = utcNow();
  const std::string payload = record.dump();
  std::string bytes(kMagic, 4);
  putU32(bytes, std::uint32_t(payload.size()));
  putU32(bytes, crc32(payload.data(), payload.size()));
  bytes += payload;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() || std::fflush(file_) != 0)
    throw Error(ErrorCode::WriteFailed, path_, "cannot append to the session log");
}

SessionLog readSessionLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::FileNotFound, path, "cannot open the session log");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseSessionLog(bytes, path);
}

SessionLog parseSessionLog(const std::string& bytes, const std::string& label) {
  const std::string& path = label;
  if (!bytes.empty() &&
      std::memcmp(bytes.data(), kMagic, std::min<std::size_t>(4, bytes.size())) != 0)
    throw Error(ErrorCode::FileUnreadable, path, "not a Plumb session log");
  SessionLog log;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t at = 0;
  while (at < bytes.size()) {
    const std::size_t left = bytes.size() - at;
    if (left < kFrame) {
      log.lost =
          "the log ends inside the frame of record " + std::to_string(log.records.size() + 1);
      break;
    }
    if (std::memcmp(data + at, kMagic, 4) != 0) {
      log.lost = "record " + std::to_string(log.records.size() + 1) + " is not framed (damaged)";
      break;
    }
    const std::uint32_t size = getU32(data + at + 4);
    if (size > kMaxRecord) {
      log.lost = "record " + std::to_string(log.records.size() + 1) + " has an impossible size";
      break;
    }
    if (left - kFrame < size) {
      log.lost = "the log ends inside record " + std::to_string(log.records.size() + 1) +
                 " (the session was cut while writing it)";
      break;
    }
    const char* payload = bytes.data() + at + kFrame;
    if (crc32(payload, size) != getU32(data + at + 8)) {
      log.lost = "record " + std::to_string(log.records.size() + 1) + " fails its checksum";
      break;
    }
    nlohmann::json record = nlohmann::json::parse(payload, payload + size, nullptr, false);
    if (record.is_discarded() || !record.is_object()) {
      log.lost = "record " + std::to_string(log.records.size() + 1) + " is not a JSON object";
      break;
    }
    log.records.push_back(std::move(record));
    at += kFrame + size;
  }
  log.bytesRead = at;
  log.bytesLost = bytes.size() - at;
  return log;
}

}  // namespace plumb
