#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <Eigen/Geometry>

#include "TestSupport.h"
#include "engine/headset/capture/SyntheticRecording.h"
#include "headset/capture/Recording.h"
#include "headset/capture/StreamRecorderTar.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using namespace test;

class RecordingFiles : public RecordingFolder {};

TEST_F(RecordingFiles, RoundTripIsBitExact) {
  const Recording read = readRecording(folder_);
  EXPECT_EQ(read.skippedFrames, 0u);
  EXPECT_TRUE(read.warnings.empty()) << read.warnings.front();
  ASSERT_EQ(read.lut.size(), kPixels);
  for (std::size_t i = 0; i < kPixels; ++i) ASSERT_EQ(read.lut[i], original_.lut[i]) << i;
  for (int i = 0; i < 16; ++i)
    EXPECT_EQ(read.rig2cam(i / 4, i % 4), original_.rig2cam(i / 4, i % 4));
  ASSERT_EQ(read.frames.size(), 3u);
  for (std::size_t f = 0; f < 3; ++f) {
    const DepthFrame& a = original_.frames[f];
    const DepthFrame& b = read.frames[f];
    EXPECT_EQ(b.timestamp, a.timestamp);
    EXPECT_TRUE(b.depthMm == a.depthMm) << "frame " << f;
    EXPECT_TRUE(b.activeBrightness == a.activeBrightness) << "frame " << f;
    for (int i = 0; i < 16; ++i) EXPECT_EQ(b.rig2world(i / 4, i % 4), a.rig2world(i / 4, i % 4));
  }
  EXPECT_EQ(read.frames[0].depthMm[0], 0);
  EXPECT_EQ(read.frames[0].depthMm[1], 65535);
}

TEST_F(RecordingFiles, FramesComeInTimestampOrderAndAbIsOptional) {
  Recording shuffled = original_;
  std::swap(shuffled.frames[0], shuffled.frames[2]);
  shuffled.frames[1].activeBrightness.clear();
  writeRecording(shuffled, folder_);
  const Recording read = readRecording(folder_);
  ASSERT_EQ(read.frames.size(), 3u);
  for (std::size_t f = 0; f < 3; ++f)
    EXPECT_EQ(read.frames[f].timestamp, original_.frames[f].timestamp);
  EXPECT_TRUE(read.frames[1].activeBrightness.empty());
  EXPECT_TRUE(read.frames[0].activeBrightness == original_.frames[0].activeBrightness);
  EXPECT_TRUE(read.frames[2].depthMm == original_.frames[2].depthMm);
}

TEST_F(RecordingFiles, CameraToWorldIsRig2WorldTimesInverseExtrinsics) {
  const Recording read = readRecording(folder_);
  for (std::size_t f = 0; f < read.frames.size(); ++f) {
    const Eigen::Matrix4d expected = read.frames[f].rig2world * read.rig2cam.inverse();
    const Eigen::Matrix4d cam2world = read.cameraToWorld(f);
    EXPECT_TRUE(cam2world.isApprox(expected, 1e-12)) << cam2world << "\n" << expected;
    // The camera origin maps to where the rig sees the camera, in world coordinates.
    EXPECT_TRUE((cam2world * read.rig2cam).isApprox(read.frames[f].rig2world, 1e-12));
  }
  EXPECT_EQ(errorOf([&] { read.cameraToWorld(3); }).code(), ErrorCode::InvalidArgument);
}

TEST_F(RecordingFiles, TarHoldsBigEndianPgmsInUstarBlocks) {
  const std::string tar = test::readFile(path(kTar));
  ASSERT_EQ(tar.size() % 512, 0u);
  // First entry: the depth image of the first frame, read straight from the bytes.
  const std::string name = std::to_string(kFirstTimestamp) + ".pgm";
  EXPECT_EQ(std::string(tar.c_str()), name);
  EXPECT_EQ(std::memcmp(tar.data() + 257,
                        "ustar\0"
                        "00",
                        8),
            0);
  const std::string header = "P5\n320 288\n65535\n";
  const std::size_t size = header.size() + 2 * kPixels;
  EXPECT_EQ(std::strtoull(tar.data() + 124, nullptr, 8), size);
  unsigned sum = 0;
  for (std::size_t i = 0; i < 512; ++i)
    sum += (i >= 148 && i < 156) ? ' ' : static_cast<unsigned char>(tar[i]);
  EXPECT_EQ(std::strtoul(tar.data() + 148, nullptr, 8), sum);
  ASSERT_GT(tar.size(), 512 + size);
  EXPECT_EQ(tar.compare(512, header.size(), header), 0);
  const auto byte = [&](std::size_t sample, int which) {
    return static_cast<unsigned char>(tar[512 + header.size() + 2 * sample + std::size_t(which)]);
  };
  EXPECT_EQ(byte(0, 0), 0x00);
  EXPECT_EQ(byte(1, 0), 0xff);
  EXPECT_EQ(byte(1, 1), 0xff);
  EXPECT_EQ(byte(2, 0), 0x12);  // 0x1234, most significant byte first
  EXPECT_EQ(byte(2, 1), 0x34);
  // The next header is at the next 512-byte boundary, and the archive ends with two zero blocks.
  const std::size_t next = 512 + (size + 511) / 512 * 512;
  EXPECT_EQ(std::string(tar.c_str() + next), std::to_string(kFirstTimestamp) + "_ab.pgm");
  EXPECT_EQ(tar.substr(tar.size() - 1024), std::string(1024, '\0'));
}

TEST_F(RecordingFiles, TextFilesFollowTheStreamRecorderLayout) {
  // The LUT is little-endian float32, rows outer.
  const std::string lut = test::readFile(path(kLut));
  ASSERT_EQ(lut.size(), kPixels * 12);
  const float x = original_.lut[1].x();
  std::uint32_t u;
  std::memcpy(&u, &x, 4);
  for (int b = 0; b < 4; ++b)
    EXPECT_EQ(static_cast<unsigned char>(lut[12 + b]), (u >> (8 * b)) & 0xff);
  // rig2world: "ts,m11,m21,m31,m41,...": the fourth number is WinRT m41, the translation x,
  // which is the last column of the first row of the column-vector matrix.
  std::istringstream lines(test::readFile(path(kRig2World)));
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  ASSERT_EQ(fields.size(), 17u);
  EXPECT_EQ(fields[0], std::to_string(kFirstTimestamp));
  EXPECT_EQ(std::stod(fields[4]), original_.frames[0].rig2world(0, 3));
  EXPECT_EQ(std::stod(fields[13]), 0.0);  // m14: the row-vector matrix has 0 0 0 1 in column 4
  EXPECT_EQ(std::stod(fields[16]), 1.0);
}

TEST_F(RecordingFiles, ReadsWhitespaceExtrinsicsAndCrLfLines) {
  std::string extrinsics = test::readFile(path(kExtrinsics));
  std::replace(extrinsics.begin(), extrinsics.end(), ',', ' ');
  writeBytes(path(kExtrinsics), extrinsics);
  std::string rig2world = test::readFile(path(kRig2World));
  std::string crlf;
  for (char c : rig2world) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  writeBytes(path(kRig2World), crlf + "\r\n");
  const Recording read = readRecording(folder_);
  EXPECT_EQ(read.rig2cam, original_.rig2cam);
  ASSERT_EQ(read.frames.size(), 3u);
  EXPECT_EQ(read.frames[2].rig2world, original_.frames[2].rig2world);
}

TEST_F(RecordingFiles, FramesWithoutPoseAreSkippedWithAWarning) {
  const std::string rig2world = test::readFile(path(kRig2World));
  const std::size_t second = rig2world.find('\n') + 1;
  const std::size_t third = rig2world.find('\n', second) + 1;
  writeBytes(path(kRig2World), rig2world.substr(0, second) + rig2world.substr(third));
  const Recording read = readRecording(folder_);
  ASSERT_EQ(read.frames.size(), 2u);
  EXPECT_EQ(read.skippedFrames, 1u);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_TRUE(contains(read.warnings[0], std::to_string(original_.frames[1].timestamp)));
  EXPECT_EQ(read.frames[1].timestamp, original_.frames[2].timestamp);
  EXPECT_EQ(read.frames[1].rig2world, original_.frames[2].rig2world);

  writeBytes(path(kRig2World), "\n");
  const Error none = errorOf([&] { readRecording(folder_); });
  EXPECT_EQ(none.code(), ErrorCode::FileUnreadable);
  EXPECT_EQ(none.path(), path(kRig2World));
}

TEST_F(RecordingFiles, OtherFilesAndEntriesAreIgnoredAndFolderPrefixesDropped) {
  writeBytes(path("PV.tar"), "not a tar at all");
  writeBytes(path("2023-05-04-101500_pv.txt"), "garbage");
  writeBytes(path("2023-05-04-101500_head_hand_eye.csv"), "garbage");
  const std::string folderInTar(130, 'd');  // long enough to need the ustar prefix field
  TarWriter tar;
  tar.add("notes.txt", "hello");
  const std::string raw = test::readFile(path(kTar));  // reuse the written depth PGMs
  for (const TarEntry& e : indexTar(raw, "test").files) {
    if (e.name.find("_ab") == std::string::npos)
      tar.add(folderInTar + "/" + e.name, std::string_view(raw).substr(e.offset, e.size));
  }
  writeBytes(path(kTar), tar.finish());
  const Recording read = readRecording(folder_);
  ASSERT_EQ(read.frames.size(), 3u);
  EXPECT_TRUE(read.frames[1].depthMm == original_.frames[1].depthMm);
  EXPECT_TRUE(read.frames[1].activeBrightness.empty());
  ASSERT_EQ(read.warnings.size(), 1u);  // notes.txt
  EXPECT_TRUE(contains(read.warnings[0], "notes.txt"));
}

TEST(StreamRecorderTar, ReadsV7GnuAndLongNameHeaders) {
  TarWriter writer;
  writer.add("a.pgm", "0123456789");
  writer.add("b.pgm", std::string(600, 'b'));
  std::string tar = writer.finish();
  // First header as plain v7 (no magic), second with the GNU magic "ustar  \0".
  std::memset(&tar[257], 0, 8);
  rechecksum(tar, 0);
  std::memcpy(&tar[1024 + 257], "ustar  \0", 8);
  rechecksum(tar, 1024);
  // Prepend a GNU 'L' entry naming the next entry, and a directory entry.
  const std::string longName = std::string(150, 'x') + "/133.pgm";
  TarWriter prefix;
  prefix.add("dir/", "");
  prefix.add("././@LongLink", longName + '\0');
  std::string head = prefix.finish();
  head.resize(head.size() - 1024);
  head[156] = '5';
  rechecksum(head, 0);
  head[512 + 156] = 'L';
  rechecksum(head, 512);
  const TarIndex index = indexTar(head + tar, "test.tar");
  ASSERT_EQ(index.files.size(), 2u);
  EXPECT_TRUE(index.endMarker);
  EXPECT_EQ(index.files[0].name, longName);
  EXPECT_EQ(index.files[0].size, 10u);
  EXPECT_EQ((head + tar).substr(index.files[0].offset, 10), "0123456789");
  EXPECT_EQ(index.files[1].name, "b.pgm");
  EXPECT_EQ(index.files[1].size, 600u);
  // Both checksum conventions are accepted: a high byte in the name changes only the signed sum.
  TarWriter high;
  high.add("\xe9.pgm", "x");
  std::string h = high.finish();
  EXPECT_EQ(indexTar(h, "h.tar").files.size(), 1u);
  rechecksum(h, 0, true);
  EXPECT_EQ(indexTar(h, "h.tar").files.size(), 1u);
  h[0] = 'a';  // now neither sum matches
  EXPECT_EQ(errorOf([&] { indexTar(h, "h.tar"); }).code(), ErrorCode::Corrupt);
}

// Cut at chosen places in the tar structure, then at every 1 % of the file.
TEST_F(RecordingFiles, ACutTarKeepsEveryCompleteFrameAndSaysSo) {
  const std::string tar = test::readFile(path(kTar));
  const std::size_t pgmSize = 17 + 2 * kPixels;
  const std::size_t padded = (pgmSize + 511) / 512 * 512;
  // Where each depth image's data ends in the whole archive.
  std::vector<std::size_t> depthEnds;
  for (const TarEntry& e : indexTar(tar, "whole.tar").files)
    if (!contains(e.name, "_ab")) depthEnds.push_back(e.offset + e.size);
  ASSERT_EQ(depthEnds.size(), 3u);
  const std::vector<std::size_t> cuts = {
      100,                      // inside the first header
      511,                      // one byte short of the first header
      512,                      // after the header, before any data
      512 + 1000,               // inside the data
      512 + 1024,               // at a block boundary inside the data
      512 + pgmSize,            // after the data, inside the padding
      512 + padded + 300,       // inside the second header
      tar.size() / 2,           // somewhere in the middle
      tar.size() - 1024 - 100,  // inside the last entry's padding
      tar.size() - 700,         // inside the first end block
  };
  std::vector<std::size_t> everyPercent = cuts;
  for (int percent = 1; percent < 100; ++percent)
    everyPercent.push_back(tar.size() * std::size_t(percent) / 100);
  for (std::size_t cut : everyPercent) {
    writeBytes(path(kTar), tar.substr(0, cut));
    std::size_t complete = 0;
    for (std::size_t end : depthEnds) complete += end <= cut ? 1 : 0;
    if (complete == 0) {
      // Nothing to recover: a clear error naming the archive.
      const Error e = errorOf([&] { readRecording(folder_); });
      EXPECT_EQ(e.code(), ErrorCode::Truncated) << "cut at " << cut << ": " << e.what();
      EXPECT_EQ(e.path(), path(kTar)) << "cut at " << cut;
      EXPECT_TRUE(contains(e.what(), kTar)) << e.what();
      continue;
    }
    const Recording read = readRecording(folder_);
    EXPECT_EQ(read.frames.size(), complete) << "cut at " << cut;
    bool said = false;
    for (const std::string& w : read.warnings)
      said = said || contains(w, "cut short") || contains(w, "end-of-archive");
    EXPECT_TRUE(said) << "cut at " << cut << ": the loss was not reported";
  }
  // Cut exactly after the last entry: readable, with a warning about the missing end blocks.
  writeBytes(path(kTar), tar.substr(0, tar.size() - 1024));
  const Recording read = readRecording(folder_);
  EXPECT_EQ(read.frames.size(), 3u);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_TRUE(contains(read.warnings[0], "end-of-archive"));
  // An empty archive holds no frames.
  writeBytes(path(kTar), TarWriter().finish());
  const Error empty = errorOf([&] { readRecording(folder_); });
  EXPECT_EQ(empty.code(), ErrorCode::FileUnreadable);
  EXPECT_EQ(empty.path(), path(kTar));
}

TEST_F(RecordingFiles, FlippedTarChecksumByteIsCorrupt) {
  std::string tar = test::readFile(path(kTar));
  const std::size_t second = 512 + (17 + 2 * kPixels + 511) / 512 * 512;
  for (std::size_t at : {std::size_t(150), second + 152}) {
    std::string bad = tar;
    bad[at] = bad[at] == '7' ? '6' : char(bad[at] + 1);
    writeBytes(path(kTar), bad);
    const Error e = errorOf([&] { readRecording(folder_); });
    EXPECT_EQ(e.code(), ErrorCode::Corrupt) << e.what();
    EXPECT_EQ(e.path(), path(kTar));
    EXPECT_TRUE(contains(e.what(), "checksum")) << e.what();
  }
  // A changed size field is caught by the checksum too.
  std::string bad = tar;
  bad[130] = '7';
  writeBytes(path(kTar), bad);
  EXPECT_EQ(errorOf([&] { readRecording(folder_); }).code(), ErrorCode::Corrupt);
}

TEST_F(RecordingFiles, PgmWithWrongHeaderOrSizeIsNamed) {
  const std::string ts = std::to_string(kFirstTimestamp + 2000000);
  const std::string good = "P5\n320 288\n65535\n";
  struct Case {
    std::string bytes;
    ErrorCode code;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {pgm("P5\n319 288\n65535\n", std::size_t{319} * 288 * 2), ErrorCode::Corrupt, "319"},
      {pgm("P5\n320 287\n65535\n", std::size_t{320} * 287 * 2), ErrorCode::Corrupt, "287"},
      {pgm("P2\n320 288\n65535\n", 2 * kPixels), ErrorCode::Corrupt, "P5"},
      {pgm("P5\n320 288\n255\n", kPixels), ErrorCode::Corrupt, "255"},
      {pgm(good, 2 * kPixels - 1), ErrorCode::Truncated, "sample bytes"},
      {pgm(good, 2 * kPixels + 2), ErrorCode::Corrupt, "sample bytes"},
      {"P5\n320 28", ErrorCode::Truncated, "header"},
      {"P5\n320 x88\n65535\n", ErrorCode::Corrupt, "height"},
      {"", ErrorCode::Corrupt, "P5"},
  };
  for (const Case& c : cases) {
    for (const char* suffix : {".pgm", "_ab.pgm"}) {
      const bool badDepth = std::string(suffix) == ".pgm";
      TarWriter tar;
      for (const DepthFrame& f : original_.frames) {
        const std::string name = std::to_string(f.timestamp);
        const bool bad = name == ts;
        tar.add(name + ".pgm", bad && badDepth ? c.bytes : pgm(good, 2 * kPixels));
        tar.add(name + "_ab.pgm", bad && !badDepth ? c.bytes : pgm(good, 2 * kPixels));
      }
      writeBytes(path(kTar), tar.finish());
      const Error e = errorOf([&] { readRecording(folder_); });
      EXPECT_EQ(e.code(), c.code) << e.what();
      EXPECT_EQ(e.path(), path(kTar));
      EXPECT_TRUE(contains(e.what(), ts + suffix)) << e.what();
      EXPECT_TRUE(contains(e.detail(), c.mentions)) << e.what();
    }
  }
}

TEST_F(RecordingFiles, LutOfTheWrongSizeIsNamed) {
  const std::string lut = test::readFile(path(kLut));
  writeBytes(path(kLut), lut.substr(0, lut.size() - 1));
  Error e = errorOf([&] { readRecording(folder_); });
  EXPECT_EQ(e.code(), ErrorCode::Truncated);
  EXPECT_EQ(e.path(), path(kLut));
  EXPECT_TRUE(contains(e.what(), kLut));
  writeBytes(path(kLut), lut + "x");
  e = errorOf([&] { readRecording(folder_); });
  EXPECT_EQ(e.code(), ErrorCode::Corrupt);
  EXPECT_EQ(e.path(), path(kLut));
}

TEST_F(RecordingFiles, BadTextLinesAreNamed) {
  const std::string rig2world = test::readFile(path(kRig2World));
  const std::size_t second = rig2world.find('\n') + 1;
  const std::size_t lastComma = rig2world.rfind(',', rig2world.find('\n', second));
  // Line 2 with 15 numbers after its timestamp.
  writeBytes(path(kRig2World),
             rig2world.substr(0, lastComma) + rig2world.substr(rig2world.find('\n', second)));
  Error e = errorOf([&] { readRecording(folder_); });
  EXPECT_EQ(e.code(), ErrorCode::Corrupt);
  EXPECT_EQ(e.path(), path(kRig2World));
  EXPECT_TRUE(contains(e.what(), kRig2World));
  EXPECT_TRUE(contains(e.detail(), "line 2")) << e.what();
  EXPECT_TRUE(contains(e.detail(), "16 numbers")) << e.what();
  // A number that is not one, and a timestamp that is not one.
  std::string bad = rig2world;
  bad[second + 25] = 'q';
  writeBytes(path(kRig2World), bad);
  e = errorOf([&] { readRecording(folder_); });
  EXPECT_EQ(e.path(), path(kRig2World));
  EXPECT_TRUE(contains(e.detail(), "line 2")) << e.what();
  writeBytes(path(kRig2World), "-5" + rig2world.substr(rig2world.find(',')));
  e = errorOf([&] { readRecording(folder_); });
  EXPECT_TRUE(contains(e.detail(), "timestamp")) << e.what();
  writeBytes(path(kRig2World), rig2world);

  writeBytes(path(kExtrinsics), "1,0,0,0,0,1,0,0,0,0,1,0,0,0,zero,1\n");
  e = errorOf([&] { readRecording(folder_); });
  EXPECT_EQ(e.code(), ErrorCode::Corrupt);
  EXPECT_EQ(e.path(), path(kExtrinsics));
  EXPECT_TRUE(contains(e.detail(), "zero")) << e.what();
  writeBytes(path(kExtrinsics), "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0\n");
  e = errorOf([&] { readRecording(folder_); });
  EXPECT_EQ(e.path(), path(kExtrinsics));
  EXPECT_TRUE(contains(e.detail(), "15")) << e.what();
}

TEST_F(RecordingFiles, MissingFolderOrFileIsNamed) {
  const std::string missing = dir_.file("no-such-recording");
  Error e = errorOf([&] { readRecording(missing); });
  EXPECT_EQ(e.code(), ErrorCode::FileNotFound);
  EXPECT_EQ(e.path(), missing);
  for (const char* name : {kTar, kLut, kExtrinsics, kRig2World}) {
    const std::string saved = test::readFile(path(name));
    std::filesystem::remove(path(name));
    e = errorOf([&] { readRecording(folder_); });
    EXPECT_EQ(e.code(), ErrorCode::FileNotFound) << name;
    EXPECT_EQ(e.path(), path(name));
    writeBytes(path(name), saved);
  }
  EXPECT_EQ(readRecording(folder_).frames.size(), 3u);
}

TEST_F(RecordingFiles, ReportsProgressPerFrameAndCancels) {
  std::vector<double> fractions;
  Progress progress;
  progress.report = [&](const std::string& stage, double f) {
    EXPECT_EQ(stage, "reading depth frames");
    fractions.push_back(f);
  };
  readRecording(folder_, progress);
  ASSERT_EQ(fractions.size(), 4u);  // one per frame, then 1
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);
  std::atomic<bool> cancel{true};
  progress.cancel = &cancel;
  EXPECT_EQ(errorOf([&] { readRecording(folder_, progress); }).code(), ErrorCode::Cancelled);
}

TEST_F(RecordingFiles, WriterRejectsWhatTheReaderCouldNotRead) {
  Recording bad = original_;
  bad.frames[1].depthMm.pop_back();
  EXPECT_EQ(errorOf([&] { writeRecording(bad, folder_); }).code(), ErrorCode::InvalidArgument);
  bad = original_;
  bad.frames[2].timestamp = bad.frames[0].timestamp;
  EXPECT_EQ(errorOf([&] { writeRecording(bad, folder_); }).code(), ErrorCode::InvalidArgument);
  bad = original_;
  bad.lut.pop_back();
  EXPECT_EQ(errorOf([&] { writeRecording(bad, folder_); }).code(), ErrorCode::InvalidArgument);
  bad = original_;
  bad.frames.clear();
  EXPECT_EQ(errorOf([&] { writeRecording(bad, folder_); }).code(), ErrorCode::InvalidArgument);
  EXPECT_EQ(readRecording(folder_).frames.size(), 3u);  // nothing was overwritten
}

TEST_F(RecordingFiles, NeverCrashesOnDamagedBytes) {
  // Random damage to the tar headers and PGM headers, and random truncation of the text files:
  // every read either succeeds or throws plumb::Error.
  const std::string tar = test::readFile(path(kTar));
  const std::string rig2world = test::readFile(path(kRig2World));
  std::vector<std::size_t> hot;  // header bytes of every entry and the PGM header after it
  for (const TarEntry& e : indexTar(tar, "t").files) {
    for (std::size_t i = e.offset - 512; i < e.offset + 20; ++i) hot.push_back(i);
  }
  std::mt19937 random(1234);
  int errors = 0;
  for (int round = 0; round < 150; ++round) {
    std::string damaged = tar;
    const int flips = 1 + int(random() % 4);
    for (int k = 0; k < flips; ++k) damaged[hot[random() % hot.size()]] = char(random());
    if (round % 3 == 0) rechecksum(damaged, 0);  // let the damage pass the first checksum
    writeBytes(path(kTar), damaged);
    writeBytes(path(kRig2World), rig2world.substr(0, random() % (rig2world.size() + 1)));
    try {
      readRecording(folder_);
    } catch (const Error&) {
      ++errors;
    }
  }
  EXPECT_GT(errors, 0);
}

}  // namespace
}  // namespace plumb
