// The recording read frame by frame: the same frames as the whole-recording reader, from a folder
// or from memory, with memory that does not follow the archive's size.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "TestSupport.h"
#include "engine/headset/capture/SyntheticRecording.h"
#include "headset/capture/RecordingReader.h"
#include "headset/capture/ScanFusion.h"
#include "headset/capture/StreamRecorderTar.h"

namespace plumb {
namespace {

using namespace test;

void expectSameFrame(const DepthFrame& read, const DepthFrame& original) {
  EXPECT_EQ(read.timestamp, original.timestamp);
  EXPECT_EQ(read.depthMm, original.depthMm);
  EXPECT_EQ(read.activeBrightness, original.activeBrightness);
  EXPECT_EQ(read.rig2world, original.rig2world);
}

class RecordingReaderTest : public RecordingFolder {};

TEST_F(RecordingReaderTest, ListsTheFramesAndReadsEachWhenAsked) {
  const RecordingReader reader(folder_);
  ASSERT_EQ(reader.frameCount(), original_.frames.size());
  EXPECT_EQ(reader.lut(), original_.lut);
  EXPECT_EQ(reader.rig2cam(), original_.rig2cam);
  for (std::size_t i = reader.frameCount(); i-- > 0;) {  // any order
    EXPECT_EQ(reader.timestamp(i), original_.frames[i].timestamp);
    EXPECT_EQ(reader.rig2world(i), original_.frames[i].rig2world);
    expectSameFrame(reader.frame(i), original_.frames[i]);
  }
  EXPECT_EQ(errorOf([&] { (void)reader.frame(3); }).code(), ErrorCode::InvalidArgument);
}

TEST_F(RecordingReaderTest, ReadsTheSameFromMemoryAndNamesTheFilesAsInAFolder) {
  const std::string lut = readFile(path(kLut)), extrinsics = readFile(path(kExtrinsics));
  const std::string poses = readFile(path(kRig2World)), tar = readFile(path(kTar));
  const RecordingReader reader(RecordingBytes{lut, extrinsics, poses, tar, "here"});
  ASSERT_EQ(reader.frameCount(), 3u);
  for (std::size_t i = 0; i < 3; ++i) expectSameFrame(reader.frame(i), original_.frames[i]);
  const std::string cut = tar.substr(0, 1024);  // one header and half a frame
  const Error e = errorOf([&] { RecordingReader(RecordingBytes{lut, extrinsics, poses, cut}); });
  EXPECT_EQ(e.code(), ErrorCode::Truncated) << e.what();
  EXPECT_EQ(e.path(), "recording/Depth Long Throw.tar");
}

TEST_F(RecordingReaderTest, FusingFrameByFrameGivesTheWholeRecordingsScan) {
  Recording ranged = original_;  // smooth ranges the fusion keeps: 1.0 to 1.3 m
  for (DepthFrame& f : ranged.frames)
    for (std::size_t k = 0; k < f.depthMm.size(); ++k)
      f.depthMm[k] = std::uint16_t(1000 + k % std::size_t(kLongThrowWidth));
  writeRecording(ranged, folder_);
  const FusedScan whole = fuseRecording(readRecording(folder_));
  const FusedScan streamed = fuseRecording(RecordingReader(folder_));
  ASSERT_GT(whole.points.size(), 1000u);
  EXPECT_EQ(streamed.points, whole.points);
  EXPECT_EQ(streamed.viewpoints, whole.viewpoints);
  EXPECT_EQ(streamed.pointsPerSector, whole.pointsPerSector);
}

/// A ustar header for a regular file of `size` bytes whose data is not written (a hole).
std::string holeHeader(const std::string& name, std::uint64_t size) {
  TarWriter writer;
  writer.add(name, "");
  std::string header = writer.finish().substr(0, 512);
  for (int d = 10; d >= 0; --d, size >>= 3) header[124 + std::size_t(d)] = char('0' + (size & 7));
  header[135] = '\0';
  rechecksum(header, 0);
  return header;
}

// Hardening 8: a sparse archive that declares 8 GB is listed by its headers, and its frames are
// read one at a time; the whole-archive reader held all of it (8.2 GB peak).
TEST_F(RecordingReaderTest, AnEightGigabyteSparseArchiveIsReadInLittleMemory) {
  const std::string tar = readFile(path(kTar));
  const auto index = indexTar(tar, kTar);
  const std::size_t afterTwoFrames = index.files[4].offset - 512;  // depth + AB per frame
  constexpr std::uint64_t kHole = (8ull << 30) - 512;
  {
    std::ofstream out(path(kTar), std::ios::binary | std::ios::trunc);
    out.write(tar.data(), std::streamsize(afterTwoFrames));
    out << holeHeader("scratch.bin", kHole);
    out.seekp(std::streamoff(afterTwoFrames + 512 + kHole));
    out.write(tar.data() + afterTwoFrames, std::streamsize(tar.size() - afterTwoFrames));
  }
  struct stat st {};
  ASSERT_EQ(stat(path(kTar).c_str(), &st), 0);
  ASSERT_GT(std::uint64_t(st.st_size), 8ull << 30);
  if (std::uint64_t(st.st_blocks) * 512 > (64ull << 20))
    GTEST_SKIP() << "the file system here does not keep holes: the archive would fill the disk";
  const std::uint64_t before = peakRssBytes();
  const Recording read = readRecording(folder_);
  const std::uint64_t grew = peakRssBytes() - before;
  ASSERT_EQ(read.frames.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) expectSameFrame(read.frames[i], original_.frames[i]);
  EXPECT_TRUE(std::any_of(read.warnings.begin(), read.warnings.end(),
                          [](const std::string& w) { return contains(w, "scratch.bin"); }));
  EXPECT_LT(grew, 64ull << 20) << "peak memory grew by " << grew / (1 << 20) << " MB";
}

// A lying entry is refused by its size before any of it is read.
TEST_F(RecordingReaderTest, AnImageLargerThanALongThrowImageIsRefusedUnread) {
  const std::string tar = readFile(path(kTar));
  const std::string ts = std::to_string(original_.frames[1].timestamp);
  std::ofstream out(path(kTar), std::ios::binary | std::ios::trunc);
  const auto index = indexTar(tar, kTar);
  const std::size_t secondFrame = index.files[2].offset - 512;
  out.write(tar.data(), std::streamsize(secondFrame));
  constexpr std::uint64_t kSize = 4ull << 30;
  out << holeHeader(ts + ".pgm", kSize);
  out.seekp(std::streamoff(secondFrame + 512 + kSize));
  out.write(std::string(1024, '\0').data(), 1024);
  out.close();
  const RecordingReader reader(folder_);
  ASSERT_EQ(reader.frameCount(), 2u);
  const std::uint64_t before = peakRssBytes();
  const Error e = errorOf([&] { (void)reader.frame(1); });
  EXPECT_EQ(e.code(), ErrorCode::Corrupt) << e.what();
  EXPECT_TRUE(contains(e.what(), ts + ".pgm")) << e.what();
  EXPECT_LT(peakRssBytes() - before, 64ull << 20);
}

}  // namespace
}  // namespace plumb
