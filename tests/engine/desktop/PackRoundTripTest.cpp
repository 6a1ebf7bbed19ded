// The pack writer and the headset's pack reader: round trip, and every kind of damaged file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "SamplePack.h"
#include "TestSupport.h"
#include "desktop/pack/PackWriter.h"
#include "headset/common/Error.h"
#include "headset/pack/PackFormat.h"
#include "headset/pack/PackReader.h"

namespace plumb {
namespace {

Pack parse(const std::string& bytes) {
  return readPackBytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(),
                       "t.plumbpack");
}

TEST(Pack, RoundTripKeepsEverything) {
  const Pack pack = samplePack();
  test::TempDir dir;
  const std::string path = dir.file("site.plumbpack");
  const std::string hash = writePackFile(pack, path);
  const Pack read = readPackFile(path);
  EXPECT_EQ(read.contentSha256, hash);
  EXPECT_EQ(read.formatVersion, int(kPackFormatVersion));
  EXPECT_EQ(read.origin, pack.origin);  // double precision survives
  EXPECT_EQ(read.sourceName, pack.sourceName);
  ASSERT_EQ(read.elements.size(), 2u);
  EXPECT_EQ(read.elements[0].globalId, pack.elements[0].globalId);
  ASSERT_EQ(read.markers.size(), 1u);
  EXPECT_EQ(read.markers[0].id, "M01");
  EXPECT_EQ(read.markers[0].workspace, 1);
  EXPECT_EQ(read.markers[0].sizeM, 0.15);
  EXPECT_EQ(read.markers[0].T_bim_from_marker, pack.markers[0].T_bim_from_marker);
  ASSERT_EQ(read.workspaces.size(), pack.workspaces.size());
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    const PackWorkspace& a = pack.workspaces[w];
    const PackWorkspace& b = read.workspaces[w];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.probes, b.probes);
    ASSERT_EQ(b.spaces.size(), 1u);
    EXPECT_EQ(b.spaces[0].probeCount, 17u);
    for (int l = 0; l < kPackLevelCount; ++l) {
      EXPECT_EQ(a.levels[l].points, b.levels[l].points);
      EXPECT_EQ(a.levels[l].normals, b.levels[l].normals);
      EXPECT_EQ(a.levels[l].elements, b.levels[l].elements);
      EXPECT_EQ(a.levels[l].fpfh, b.levels[l].fpfh);
      EXPECT_EQ(a.levels[l].voxelM, b.levels[l].voxelM);
    }
  }
  // No temporary file is left beside the pack.
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

TEST(Pack, MarkersOutsideTheDeviceLimitsAreRefused) {
  Pack pack = samplePack();
  pack.markers[0].sizeM = 0.04;  // under the 5 cm a HoloLens detects
  std::string bytes;
  EXPECT_THROW(serializePack(pack, bytes), Error);
  pack = samplePack();
  pack.markers.push_back(pack.markers[0]);  // the same id twice
  EXPECT_THROW(serializePack(pack, bytes), Error);
  // A pack whose manifest says 4 cm (written by hand, say) is refused by the reader.
  std::string text = bytesOf(samplePack());
  const std::size_t at = text.find("\"sizeM\":0.15");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "\"sizeM\":0.04");
  // The content hash no longer matches either; the reader names a problem, never crashes.
  EXPECT_THROW(parse(text), Error);
}

TEST(Pack, EveryTruncationIsReportedNeverCrashes) {
  const std::string bytes = bytesOf(samplePack());
  for (std::size_t cut = 0; cut < bytes.size(); cut += 1 + cut / 50) {
    try {
      parse(bytes.substr(0, cut));
      ADD_FAILURE() << "a pack cut at " << cut << " of " << bytes.size() << " bytes was accepted";
    } catch (const Error& e) {
      if (cut >= 8) {
        EXPECT_EQ(e.code(), ErrorCode::Truncated) << "cut at " << cut << ": " << e.what();
      }
      EXPECT_EQ(e.path(), "t.plumbpack");
    }
  }
}

TEST(Pack, CorruptionIsDetected) {
  const std::string bytes = bytesOf(samplePack());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::string damaged = bytes;
    const std::size_t at = 64 + rng() % (bytes.size() - 64);
    damaged[at] = char(damaged[at] ^ (1 + rng() % 255));
    try {
      parse(damaged);
      ADD_FAILURE() << "a flipped byte at " << at << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Corrupt);
    }
  }
  std::string wrongMagic = bytes;
  wrongMagic[0] = 'X';
  EXPECT_THROW(parse(wrongMagic), Error);
  std::string extra = bytes + "trailing";
  EXPECT_THROW(parse(extra), Error);
}

TEST(Pack, OtherVersionsAreRefusedClearly) {
  for (const auto& [version, says] :
       {std::pair<int, const char*>{int(kPackFormatVersion) + 1, "newer"},
        {1, "prepare the site again"}}) {
    std::string bytes = bytesOf(samplePack());
    bytes[8] = char(version);
    try {
      parse(bytes);
      FAIL() << "pack version " << version << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::UnsupportedVersion);
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
}

TEST(Pack, OpensWithOnlyWhatIsAskedAndReadsLevelsOnDemand) {
  const Pack pack = samplePack();
  test::TempDir dir;
  const std::string path = dir.file("site.plumbpack");
  const std::string hash = writePackFile(pack, path);
  PackLoad load;
  load.baseLevel = false;
  load.elements = false;
  load.coarseFeatures = false;
  const PackFile file(path, load);
  EXPECT_EQ(file.pack().contentSha256, hash);  // the whole content is still verified
  for (std::size_t w = 0; w < pack.workspaces.size(); ++w) {
    const PackWorkspace& a = pack.workspaces[w];
    const PackWorkspace& b = file.pack().workspaces[w];
    EXPECT_EQ(a.probes, b.probes);
    EXPECT_TRUE(b.level(PackLevelId::Base).points.empty());
    EXPECT_EQ(b.level(PackLevelId::Base).voxelM, a.level(PackLevelId::Base).voxelM);
    EXPECT_EQ(b.level(PackLevelId::Fine).points, a.level(PackLevelId::Fine).points);
    EXPECT_EQ(b.level(PackLevelId::Fine).fpfh, a.level(PackLevelId::Fine).fpfh);
    EXPECT_TRUE(b.level(PackLevelId::Fine).elements.empty());
    EXPECT_EQ(b.level(PackLevelId::Coarse).points, a.level(PackLevelId::Coarse).points);
    EXPECT_TRUE(b.level(PackLevelId::Coarse).fpfh.empty());
    for (int l = 0; l < kPackLevelCount; ++l) {
      const PackLevel read = file.readLevel(w, PackLevelId(l));
      EXPECT_EQ(read.points, a.levels[l].points);
      EXPECT_EQ(read.normals, a.levels[l].normals);
      EXPECT_EQ(read.elements, a.levels[l].elements);
      EXPECT_EQ(read.fpfh, a.levels[l].fpfh);
      EXPECT_EQ(read.fpfhRadiusM, a.levels[l].fpfhRadiusM);
    }
  }
  // A pack cut short after it was opened is a clear error, not garbage.
  std::filesystem::resize_file(path, 200);
  try {
    (void)file.readLevel(pack.workspaces.size() - 1, PackLevelId::Base);
    FAIL() << "a level past the end of the file was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Truncated);
    EXPECT_EQ(e.path(), path);
  }
}

TEST(Pack, MissingFileAndUnwritableFolderAreClearErrors) {
  try {
    readPackFile("/nonexistent/site.plumbpack");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileNotFound);
    EXPECT_EQ(e.path(), "/nonexistent/site.plumbpack");
  }
  EXPECT_THROW(writePackFile(samplePack(), "/nonexistent/dir/site.plumbpack"), Error);
}

TEST(Pack, FailedWriteLeavesNothingHalfWritten) {
  // The target is a non-empty folder, so the final rename fails (even for root).
  test::TempDir dir;
  const std::string path = dir.file("site.plumbpack");
  std::filesystem::create_directories(std::filesystem::path(path) / "keep");
  EXPECT_THROW(writePackFile(samplePack(), path), Error);
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "site.plumbpack") << "left behind: " << entry.path();
    ++entries;
  }
  EXPECT_EQ(entries, 1u);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(path) / "keep"));
}

}  // namespace
}  // namespace plumb
