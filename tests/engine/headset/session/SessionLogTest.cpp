// The session log: records come back as written; a log cut at any byte gives back every
// complete record before the cut and says what was lost; a damaged record ends the readable
// part; a file that is not a log is refused clearly.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "TestSupport.h"
#include "headset/common/Crc32.h"
#include "headset/common/Error.h"
#include "headset/session/SessionLog.h"

namespace plumb {
namespace {

std::vector<nlohmann::json> sampleRecords() {
  return {
      {{"type", "registration"},
       {"status", "registered"},
       {"workspace", 3},
       {"T_bim_from_world", {1, 0, 0, 2, 0, 0, -1, 3, 0, 1, 0, 0, 0, 0, 0, 1}}},
      {{"type", "qr"}, {"id", "M01"}, {"sizeM", 0.15}},
      {{"type", "note"}, {"text", "door frame out of plumb, \"north\" side"}},
      {{"type", "mark"}, {"atBim", {1.5, 2.25, 0.9}}},
      {{"type", "fallback"}, {"method", "manual"}},
  };
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(SessionLog, Crc32IsTheIeeeOne) {
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);  // the standard check value
  EXPECT_EQ(crc32("", 0), 0u);
}

TEST(SessionLog, RecordsComeBackAsWrittenAndAppendsContinue) {
  test::TempDir dir;
  const std::string path = dir.file(kSessionLogName);
  const std::vector<nlohmann::json> records = sampleRecords();
  {
    SessionLogWriter log(path);
    for (std::size_t i = 0; i < 3; ++i) log.append(records[i]);
  }
  {
    SessionLogWriter log(path);  // reopened: appends, never truncates
    for (std::size_t i = 3; i < records.size(); ++i) log.append(records[i]);
  }
  const SessionLog read = readSessionLog(path);
  EXPECT_TRUE(read.lost.empty()) << read.lost;
  EXPECT_EQ(read.bytesLost, 0u);
  ASSERT_EQ(read.records.size(), records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    nlohmann::json r = read.records[i];
    ASSERT_TRUE(r.contains("time"));
    EXPECT_EQ(r["time"].get<std::string>().size(), 24u);  // 2026-12-16T14:05:09.123Z
    r.erase("time");
    EXPECT_EQ(r, records[i]);
  }
  SessionLogWriter log(path);
  EXPECT_THROW(log.append({{"text", "no type"}}), Error);
}

TEST(SessionLog, ACutAtAnyByteKeepsEveryCompleteRecord) {
  test::TempDir dir;
  const std::string path = dir.file(kSessionLogName);
  std::vector<std::size_t> ends;  // file size after each record
  {
    SessionLogWriter log(path);
    for (const nlohmann::json& r : sampleRecords()) {
      log.append(r);
      ends.push_back(std::filesystem::file_size(path));
    }
  }
  const std::string bytes = readAll(path);
  const std::string cutPath = dir.file("cut.log");
  for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
    writeAll(cutPath, bytes.substr(0, cut));
    const SessionLog read = readSessionLog(cutPath);
    std::size_t complete = 0;
    while (complete < ends.size() && ends[complete] <= cut) ++complete;
    ASSERT_EQ(read.records.size(), complete) << "cut at " << cut;
    EXPECT_EQ(read.bytesRead + read.bytesLost, cut);
    const bool atBoundary = cut == 0 || (complete > 0 && ends[complete - 1] == cut);
    EXPECT_EQ(read.lost.empty(), atBoundary) << "cut at " << cut << ": " << read.lost;
  }
}

TEST(SessionLog, ADamagedRecordEndsTheReadablePart) {
  test::TempDir dir;
  const std::string path = dir.file(kSessionLogName);
  std::vector<std::size_t> ends;
  {
    SessionLogWriter log(path);
    for (const nlohmann::json& r : sampleRecords()) {
      log.append(r);
      ends.push_back(std::filesystem::file_size(path));
    }
  }
  std::string bytes = readAll(path);
  bytes[ends[1] + 20] = char(bytes[ends[1] + 20] ^ 0x20);  // inside record 3's payload
  writeAll(path, bytes);
  const SessionLog read = readSessionLog(path);
  EXPECT_EQ(read.records.size(), 2u);
  EXPECT_NE(read.lost.find("record 3"), std::string::npos) << read.lost;
  EXPECT_NE(read.lost.find("checksum"), std::string::npos) << read.lost;
  EXPECT_EQ(read.bytesLost, bytes.size() - ends[1]);
}

TEST(SessionLog, OtherFilesAreRefusedClearly) {
  test::TempDir dir;
  writeAll(dir.file("notes.txt"), "hello, this is not a log");
  try {
    readSessionLog(dir.file("notes.txt"));
    FAIL() << "a text file was read as a session log";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileUnreadable);
    EXPECT_EQ(e.path(), dir.file("notes.txt"));
  }
  try {
    readSessionLog(dir.file("absent.log"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileNotFound);
  }
}

// A session's log that is a link (planted to make plumb register --record append elsewhere) is
// refused, naming it, and what it points to is left as it was.
TEST(SessionLog, ALogThatIsALinkIsNotWrittenThrough) {
  test::TempDir dir;
  const std::string outside = dir.file("outside.txt");
  std::ofstream(outside) << "not Plumb's";
  std::filesystem::create_symlink(outside, dir.file("plumb-session.log"));
  try {
    SessionLogWriter writer(dir.file("plumb-session.log"));
    writer.append({{"type", "registration"}});
    FAIL() << "a linked log was written";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), dir.file("plumb-session.log"));
    EXPECT_NE(std::string(e.what()).find("link"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::readFile(outside), "not Plumb's");
}

}  // namespace
}  // namespace plumb
