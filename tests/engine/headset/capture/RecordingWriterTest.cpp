// The recording written frame by frame: the same files as writing it whole, nothing half-written
// in the folder until it is finished, and memory that does not follow the recording's length.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "TestSupport.h"
#include "engine/headset/capture/SyntheticRecording.h"
#include "headset/capture/RecordingReader.h"
#include "headset/capture/RecordingWriter.h"

namespace plumb {
namespace {

using namespace test;

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The names in `folder` and their bytes.
std::map<std::string, std::string> folderContents(const std::string& folder) {
  std::map<std::string, std::string> contents;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    contents[entry.path().filename().string()] = fileBytes(entry.path().string());
  return contents;
}

class RecordingWriterTest : public RecordingFolder {};

TEST_F(RecordingWriterTest, WritesTheSameFilesAsTheWholeRecordingWriter) {
  const std::string streamed = dir_.file("streamed");
  {
    RecordingWriter writer(streamed, original_.lut, original_.rig2cam);
    for (const DepthFrame& frame : original_.frames) writer.add(frame);
    EXPECT_EQ(writer.frameCount(), original_.frames.size());
    writer.finish();
  }
  EXPECT_EQ(folderContents(streamed), folderContents(folder_));
}

TEST_F(RecordingWriterTest, AnAbandonedRecordingLeavesTheFolderAsItWas) {
  const auto before = folderContents(folder_);
  {
    RecordingWriter writer(folder_, original_.lut, original_.rig2cam);
    writer.add(original_.frames[1]);
    EXPECT_GT(writer.archiveBytes(), 2 * kPixels);
    // A headset whose app stops mid-recording: the writer goes without finish().
  }
  EXPECT_EQ(folderContents(folder_), before);
  {
    RecordingWriter writer(folder_, original_.lut, original_.rig2cam);
    DepthFrame bad = original_.frames[0];
    writer.add(original_.frames[1]);
    bad.depthMm.pop_back();
    EXPECT_TRUE(contains(errorOf([&] { writer.add(bad); }).detail(), "not 320 x 288"));
  }
  EXPECT_EQ(folderContents(folder_), before);
}

TEST_F(RecordingWriterTest, RefusesFramesOutOfOrderAndRecordingsWithoutFrames) {
  const std::string other = dir_.file("other");
  RecordingWriter writer(other, original_.lut, original_.rig2cam);
  const Error none = errorOf([&] { writer.finish(); });
  EXPECT_EQ(none.code(), ErrorCode::InvalidArgument);
  EXPECT_TRUE(contains(none.detail(), "no frames"));
  writer.add(original_.frames[1]);
  const Error same = errorOf([&] { writer.add(original_.frames[1]); });
  EXPECT_TRUE(contains(same.detail(), "share a timestamp"));
  const Error earlier = errorOf([&] { writer.add(original_.frames[0]); });
  EXPECT_TRUE(contains(earlier.detail(), std::to_string(original_.frames[0].timestamp)));
  EXPECT_TRUE(contains(earlier.detail(), "comes after"));
  writer.add(original_.frames[2]);
  writer.finish();
  EXPECT_EQ(RecordingReader(other).frameCount(), 2u);
}

TEST_F(RecordingWriterTest, RefusesABadRayTableBeforeTouchingTheFolder) {
  std::vector<Eigen::Vector3f> shortTable = original_.lut;
  shortTable.pop_back();
  const std::string other = dir_.file("never");
  EXPECT_EQ(errorOf([&] { RecordingWriter(other, shortTable, original_.rig2cam); }).code(),
            ErrorCode::InvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(other));
}

TEST_F(RecordingWriterTest, MemoryDoesNotFollowTheRecordingsLength) {
  // 400 frames with their AB images are 147 MB of images: written and then read frame by frame,
  // the process holds a few frames at a time.
  constexpr std::size_t kFrames = 400;
  const std::string walk = dir_.file("walk");
  DepthFrame frame = original_.frames[0];
  const std::uint64_t before = peakRssBytes();
  {
    RecordingWriter writer(walk, original_.lut, original_.rig2cam);
    for (std::size_t f = 0; f < kFrames; ++f) {
      frame.timestamp = kFirstTimestamp + f * 2000000ull;
      frame.depthMm[5] = std::uint16_t(f);
      writer.add(frame);
    }
    writer.finish();
  }
  const RecordingReader reader(walk);
  ASSERT_EQ(reader.frameCount(), kFrames);
  for (std::size_t f = 0; f < kFrames; f += 37) EXPECT_EQ(reader.frame(f).depthMm[5], f);
  const std::uint64_t grew = peakRssBytes() - before;
  EXPECT_LT(grew, 24ull << 20) << "peak memory grew by " << grew / (1 << 20) << " MB";
}

}  // namespace
}  // namespace plumb
