#pragma once
// A small synthetic recording and the helpers the recording readers' tests share: errors, tar
// checksums and PGMs made by hand.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Geometry>

#include "TestSupport.h"
#include "headset/capture/Recording.h"
#include "headset/common/Error.h"

namespace plumb::test {

inline constexpr std::size_t kPixels = std::size_t(kLongThrowWidth) * kLongThrowHeight;
inline constexpr std::uint64_t kFirstTimestamp = 133300000000000000ull;  // FILETIME, in 2023
inline const char* const kTar = "Depth Long Throw.tar";
inline const char* const kLut = "Depth Long Throw_lut.bin";
inline const char* const kExtrinsics = "Depth Long Throw_extrinsics.txt";
inline const char* const kRig2World = "Depth Long Throw_rig2world.txt";

/// A rigid transform built from float values, so that every entry is a float widened to double.
inline Eigen::Matrix4d rigidFromFloats(float angle, const Eigen::Vector3f& axis,
                                       const Eigen::Vector3f& t) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisf(angle, axis.normalized()).toRotationMatrix();
  m.topRightCorner<3, 1>() = t;
  return m.cast<double>();
}

inline Recording syntheticRecording() {
  Recording r;
  r.lut.resize(kPixels);
  for (int y = 0; y < kLongThrowHeight; ++y) {
    for (int x = 0; x < kLongThrowWidth; ++x) {
      const Eigen::Vector3f ray((x + 0.5f - 160.0f) / 252.0f, (y + 0.5f - 144.0f) / 252.0f, 1.0f);
      r.lut[std::size_t(y) * kLongThrowWidth + std::size_t(x)] = ray.normalized();
    }
  }
  r.rig2cam = rigidFromFloats(0.37f, Eigen::Vector3f(0.2f, -1.0f, 0.4f),
                              Eigen::Vector3f(0.0123f, -0.0456f, 0.0789f));
  for (int f = 0; f < 3; ++f) {
    DepthFrame frame;
    frame.timestamp = kFirstTimestamp + std::uint64_t(f) * 2000000ull;  // 5 Hz
    frame.depthMm.resize(kPixels);
    frame.activeBrightness.resize(kPixels);
    for (std::size_t k = 0; k < kPixels; ++k) {
      frame.depthMm[k] = std::uint16_t((k * 7919u + std::size_t(f) * 13u) & 0xffffu);
      frame.activeBrightness[k] = std::uint16_t((k * 31u + std::size_t(f) * 1000u) & 0xffffu);
    }
    frame.depthMm[0] = 0;
    frame.depthMm[1] = 65535;
    frame.depthMm[2] = 0x1234;  // distinct high and low bytes, for the byte-order check
    frame.activeBrightness[3] = 65535;
    frame.rig2world = rigidFromFloats(0.5f + 0.25f * float(f), Eigen::Vector3f(0.1f, 1.0f, -0.3f),
                                      Eigen::Vector3f(1.5f + float(f), -0.25f, 3.125f * float(f)));
    r.frames.push_back(std::move(frame));
  }
  return r;
}

/// Peak resident memory of this process so far, in bytes.
inline std::uint64_t peakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return std::uint64_t(usage.ru_maxrss) * 1024;  // kilobytes on Linux
}

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

/// The Error `f` throws; a failure when it throws none.
template <class F>
Error errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no plumb::Error thrown";
  return {ErrorCode::InvalidArgument, {}, "(none thrown)"};
}

inline bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// Rewrites the checksum of the tar header at `at` after a test changed the header.
/// `signedSum` computes it the way some old writers did, over signed chars.
inline void rechecksum(std::string& tar, std::size_t at, bool signedSum = false) {
  std::memset(&tar[at + 148], ' ', 8);
  int sum = 0;
  for (std::size_t i = 0; i < 512; ++i) {
    sum +=
        signedSum ? static_cast<signed char>(tar[at + i]) : static_cast<unsigned char>(tar[at + i]);
  }
  for (int d = 5; d >= 0; --d, sum >>= 3) tar[at + 148 + std::size_t(d)] = char('0' + (sum & 7));
  tar[at + 154] = '\0';
}

inline std::string pgm(const std::string& header, std::size_t sampleBytes) {
  return header + std::string(sampleBytes, '\x01');
}

/// The synthetic recording written into a fresh folder for each test.
class RecordingFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = dir_.file("2023-05-04-101500");
    writeRecording(original_, folder_);
  }
  std::string path(const char* name) const {
    return (std::filesystem::path(folder_) / name).string();
  }

  TempDir dir_;
  std::string folder_;
  Recording original_ = syntheticRecording();
};

}  // namespace plumb::test
