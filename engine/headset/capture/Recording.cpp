#include "headset/capture/Recording.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include <Eigen/LU>

#include "headset/capture/RecordingReader.h"
#include "headset/capture/RecordingText.h"
#include "headset/capture/StreamRecorderTar.h"
#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using namespace recording;

std::string encodePgm(const std::vector<std::uint16_t>& samples) {
  std::string out = "P5\n320 288\n65535\n";
  const std::size_t header = out.size();
  out.resize(header + 2 * samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    out[header + 2 * k] = char(samples[k] >> 8);
    out[header + 2 * k + 1] = char(samples[k] & 0xff);
  }
  return out;
}

/// Unix seconds of a FILETIME, 0 before 1970.
std::uint64_t unixSeconds(std::uint64_t filetime) {
  constexpr std::uint64_t kEpochDifferenceS = 11644473600ull;
  const std::uint64_t s = filetime / 10000000ull;
  return s > kEpochDifferenceS ? s - kEpochDifferenceS : 0;
}

}  // namespace

Eigen::Matrix4d Recording::cameraToWorld(std::size_t frame) const {
  if (frame >= frames.size())
    throw Error(ErrorCode::InvalidArgument, {},
                "frame " + std::to_string(frame) + " of a recording with " +
                    std::to_string(frames.size()) + " frames");
  return frames[frame].rig2world * rig2cam.inverse();
}

Recording readRecording(const std::string& folder, const Progress& progress) {
  progress.throwIfCancelled();
  return RecordingReader(folder).readAll(progress);
}

void writeRecording(const Recording& recording, const std::string& folder) {
  if (recording.lut.size() != kPixels)
    throw Error(ErrorCode::InvalidArgument, {},
                "the LUT has " + std::to_string(recording.lut.size()) + " rays, expected 92160");
  if (recording.frames.empty())
    throw Error(ErrorCode::InvalidArgument, {}, "the recording has no frames");
  if (!recording.rig2cam.allFinite())
    throw Error(ErrorCode::InvalidArgument, {}, "the extrinsics are not finite");
  std::vector<std::uint64_t> timestamps;
  for (const DepthFrame& frame : recording.frames) {
    const std::string which = "frame " + std::to_string(frame.timestamp) + ": ";
    if (frame.depthMm.size() != kPixels)
      throw Error(ErrorCode::InvalidArgument, {}, which + "the depth image is not 320 x 288");
    if (!frame.activeBrightness.empty() && frame.activeBrightness.size() != kPixels)
      throw Error(ErrorCode::InvalidArgument, {}, which + "the AB image is not 320 x 288");
    if (!frame.rig2world.allFinite())
      throw Error(ErrorCode::InvalidArgument, {}, which + "rig2world is not finite");
    timestamps.push_back(frame.timestamp);
  }
  std::sort(timestamps.begin(), timestamps.end());
  if (std::adjacent_find(timestamps.begin(), timestamps.end()) != timestamps.end())
    throw Error(ErrorCode::InvalidArgument, {}, "two frames share a timestamp");

  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw Error(ErrorCode::WriteFailed, folder,
                ec ? ec.message() : std::string("cannot create the folder"));

  std::string lut(kLutBytes, '\0');
  for (std::size_t i = 0; i < kPixels; ++i) {
    for (int c = 0; c < 3; ++c) {
      std::uint32_t u;
      const float f = recording.lut[i][c];
      std::memcpy(&u, &f, sizeof(u));
      for (int b = 0; b < 4; ++b)
        lut[(i * 3 + std::size_t(c)) * 4 + std::size_t(b)] = char(u >> (8 * b));
    }
  }
  writeFileAtomically(joinPath(folder, kLutName), lut);

  std::string extrinsics;
  appendMatrix(extrinsics, recording.rig2cam);
  extrinsics += '\n';
  writeFileAtomically(joinPath(folder, kExtrinsicsName), extrinsics);

  std::string rig2world;
  for (const DepthFrame& frame : recording.frames) {
    rig2world += std::to_string(frame.timestamp);
    rig2world += ',';
    appendMatrix(rig2world, frame.rig2world);
    rig2world += '\n';
  }
  writeFileAtomically(joinPath(folder, kRig2WorldName), rig2world);

  TarWriter tar;
  tar.reserve(recording.frames.size() * 2 * (kSampleBytes + 1024));
  for (const DepthFrame& frame : recording.frames) {
    const std::string ts = std::to_string(frame.timestamp);
    const std::uint64_t mtime = unixSeconds(frame.timestamp);
    tar.add(ts + ".pgm", encodePgm(frame.depthMm), mtime);
    if (!frame.activeBrightness.empty())
      tar.add(ts + "_ab.pgm", encodePgm(frame.activeBrightness), mtime);
  }
  writeFileAtomically(joinPath(folder, kTarName), tar.finish());
}

}  // namespace plumb
