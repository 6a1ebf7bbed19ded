#pragma once
// Plumb's own log of a session, beside its StreamRecorder recording: registration attempts and
// their results, fallbacks used, QR detections, the user's marks and notes. Part of the headset
// engine.
//
// The log is append-only. Each record is framed and checksummed:
//   4 bytes  "PLRC"
//   4 bytes  u32 little-endian payload size
//   4 bytes  u32 little-endian CRC-32 of the payload
//   payload  one JSON object (UTF-8) with at least "type" and "time" (ISO 8601 UTC)
// A headset that dies mid-record leaves a partial last record; the reader recovers every
// complete record before it and says what was lost. A record whose checksum fails ends the
// readable part the same way (nothing after it can be trusted to be framed right).

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace plumb {

constexpr const char* kSessionLogName = "plumb-session.log";

/// Appends records to a session log, creating it when absent. Each append is written and
/// flushed before it returns.
class SessionLogWriter {
 public:
  explicit SessionLogWriter(const std::string& path);
  ~SessionLogWriter();
  SessionLogWriter(const SessionLogWriter&) = delete;
  SessionLogWriter& operator=(const SessionLogWriter&) = delete;

  /// `record` must be an object with a string "type"; "time" is added when absent.
  void append(nlohmann::json record);

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

struct SessionLog {
  std::vector<nlohmann::json> records;  ///< Every complete, intact record, in order.
  std::uint64_t bytesRead = 0;          ///< Up to the end of the last good record.
  std::uint64_t bytesLost = 0;          ///< After it.
  std::string lost;  ///< What was lost and why; empty when the whole log was read.
};

/// Reads the log at `path`. Throws Error(FileNotFound) when it cannot be opened and
/// Error(FileUnreadable) when it is not a session log at all; a cut or damaged tail is reported
/// in SessionLog::lost, never thrown.
SessionLog readSessionLog(const std::string& path);
/// The same for a log's bytes (copied from a headset, say); `label` names it in errors.
SessionLog parseSessionLog(const std::string& bytes, const std::string& label);

/// Now, as ISO 8601 UTC with milliseconds ("2026-12-16T14:05:09.123Z").
std::string utcNow();

}  // namespace plumb
