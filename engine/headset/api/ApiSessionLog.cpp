// The C API's session log (plumb/plumb.h): the app's records and the engine's registrations,
// appended to plumb-session.log as the CLI and Studio write and read them.
#include "headset/api/ApiObjects.h"
#include "headset/common/Error.h"
#include "headset/session/RegistrationRecords.h"

namespace {

using plumb::api::guarded;
using plumb::api::require;

plumb::SessionLogWriter& writerOf(PlumbSessionLog log) {
  require(log, "the session log");
  return *log->writer;
}

}  // namespace

extern "C" {

PlumbError plumbSessionLogOpen(const char* path, PlumbSessionLog* log) {
  return guarded([&] {
    require(path, "the session log's path");
    require(log, "the session log to open");
    *log = nullptr;
    auto object = std::make_unique<PlumbSessionLogObject>();
    object->writer = std::make_unique<plumb::SessionLogWriter>(path);
    *log = object.release();
  });
}

void plumbSessionLogRelease(PlumbSessionLog log) {
  delete log;
}

PlumbError plumbSessionLogAppendJson(PlumbSessionLog log, const char* jsonObject) {
  return guarded([&] {
    plumb::SessionLogWriter& writer = writerOf(log);
    require(jsonObject, "the record");
    nlohmann::json record = nlohmann::json::parse(jsonObject, nullptr, false);
    if (record.is_discarded() || !record.is_object() || !record.contains("type") ||
        !record["type"].is_string())
      throw plumb::Error(plumb::ErrorCode::InvalidArgument, "",
                         "a session log record is a JSON object with a string \"type\"");
    writer.append(std::move(record));
  });
}

PlumbError plumbSessionLogAppendResult(PlumbSessionLog log, PlumbResult result) {
  return guarded([&] {
    plumb::SessionLogWriter& writer = writerOf(log);
    require(result, "the result");
    writer.append(plumb::registrationRecord(result->result, "geometry"));
  });
}

PlumbError plumbSessionLogAppendWalkAttempt(PlumbSessionLog log, PlumbWalk walk, size_t index) {
  return guarded([&] {
    plumb::SessionLogWriter& writer = writerOf(log);
    require(walk, "the walk");
    const auto& attempts = walk->attempts();
    plumb::api::requireIndex(index, attempts.size(), "attempt");
    writer.append(plumb::walkAttemptRecord(attempts[index]));
  });
}

}  // extern "C"
