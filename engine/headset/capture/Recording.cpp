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

#include "headset/capture/RecordingText.h"
#include "headset/capture/StreamRecorderTar.h"
#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using namespace recording;

constexpr const char* kTarName = "Depth Long Throw.tar";
constexpr const char* kLutName = "Depth Long Throw_lut.bin";
constexpr const char* kExtrinsicsName = "Depth Long Throw_extrinsics.txt";
constexpr const char* kRig2WorldName = "Depth Long Throw_rig2world.txt";

constexpr std::size_t kPixels = std::size_t(kLongThrowWidth) * kLongThrowHeight;
constexpr std::size_t kLutBytes = kPixels * 3 * sizeof(float);
constexpr std::size_t kSampleBytes = kPixels * 2;

// ---- Reading the parts ----------------------------------------------------------------------

std::vector<Eigen::Vector3f> parseLut(const std::string& bytes, const std::string& path) {
  if (bytes.size() != kLutBytes)
    throw Error(bytes.size() < kLutBytes ? ErrorCode::Truncated : ErrorCode::Corrupt, path,
                "holds " + std::to_string(bytes.size()) + " bytes, expected " +
                    std::to_string(kLutBytes) + " (288 x 320 x 3 float32)");
  std::vector<Eigen::Vector3f> lut(kPixels);
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  for (std::size_t i = 0; i < kPixels; ++i) {
    for (int c = 0; c < 3; ++c, p += 4) {
      const std::uint32_t u = std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) |
                              (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
      float f;
      std::memcpy(&f, &u, sizeof(f));
      lut[i][c] = f;
    }
  }
  return lut;
}

Eigen::Matrix4d parseExtrinsics(const std::string& text, const std::string& path) {
  const std::vector<std::string_view> t = tokens(text);
  if (t.size() != 16)
    throw Error(t.size() < 16 ? ErrorCode::Truncated : ErrorCode::Corrupt, path,
                "expected 16 numbers, found " + std::to_string(t.size()));
  Eigen::Matrix4d m;
  std::string problem;
  if (!matrixFromTokens(t, 0, m, problem)) throw Error(ErrorCode::Corrupt, path, problem);
  if (!m.allFinite()) throw Error(ErrorCode::Corrupt, path, "holds a number that is not finite");
  return m;
}

std::map<std::uint64_t, Eigen::Matrix4d> parseRig2World(const std::string& text,
                                                        const std::string& path,
                                                        std::vector<std::string>& warnings) {
  std::map<std::uint64_t, Eigen::Matrix4d> poses;
  std::size_t lineNumber = 0, start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++lineNumber;
    const std::vector<std::string_view> t = tokens(line);
    if (t.empty()) continue;
    const std::string where = "line " + std::to_string(lineNumber) + ": ";
    if (t.size() != 17)
      throw Error(ErrorCode::Corrupt, path,
                  where + "expected a timestamp and 16 numbers, found " + std::to_string(t.size()) +
                      " fields");
    std::uint64_t timestamp = 0;
    if (!parseUint64(t[0], timestamp))
      throw Error(ErrorCode::Corrupt, path, where + shown(t[0]) + " is not a timestamp");
    Eigen::Matrix4d m;
    std::string problem;
    if (!matrixFromTokens(t, 1, m, problem)) throw Error(ErrorCode::Corrupt, path, where + problem);
    if (!m.allFinite()) {
      warnings.push_back(std::string(kRig2WorldName) + " " + where +
                         "pose is not finite; its frame is skipped");
      continue;
    }
    if (!poses.emplace(timestamp, m).second)
      warnings.push_back(std::string(kRig2WorldName) + " " + where + "second pose for timestamp " +
                         std::to_string(timestamp) + " ignored");
  }
  return poses;
}

std::vector<std::uint16_t> decodePgm(std::string_view data, const std::string& tarPath,
                                     const std::string& entry) {
  const std::string where = "entry '" + entry + "': ";
  const auto fail = [&](ErrorCode code, const std::string& what) {
    throw Error(code, tarPath, where + what);
  };
  if (data.size() < 2 || data[0] != 'P' || data[1] != '5')
    fail(ErrorCode::Corrupt, "not a binary PGM (no 'P5' magic)");
  std::size_t i = 2;
  const auto isSpace = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
  };
  const auto number = [&](const char* what) -> std::uint64_t {
    while (i < data.size()) {
      if (isSpace(data[i])) {
        ++i;
      } else if (data[i] == '#') {
        while (i < data.size() && data[i] != '\n') ++i;
      } else {
        break;
      }
    }
    const std::size_t first = i;
    std::uint64_t v = 0;
    while (i < data.size() && data[i] >= '0' && data[i] <= '9' && i - first < 10) {
      v = v * 10 + std::uint64_t(data[i] - '0');
      ++i;
    }
    if (i == data.size())
      fail(ErrorCode::Truncated, "the header ends before its " + std::string(what));
    if (i == first || !isSpace(data[i]))
      fail(ErrorCode::Corrupt, std::string("bad ") + what + " in the header");
    return v;
  };
  const std::uint64_t width = number("width");
  const std::uint64_t height = number("height");
  const std::uint64_t maxValue = number("maximum value");
  ++i;  // the single white space character before the samples
  if (width != std::uint64_t(kLongThrowWidth) || height != std::uint64_t(kLongThrowHeight))
    fail(ErrorCode::Corrupt, "image is " + std::to_string(width) + " x " + std::to_string(height) +
                                 ", expected 320 x 288");
  if (maxValue < 256 || maxValue > 65535)
    fail(ErrorCode::Corrupt,
         "maximum value " + std::to_string(maxValue) + ", expected 16-bit samples (65535)");
  const std::size_t bytes = data.size() - i;
  if (bytes != kSampleBytes)
    fail(bytes < kSampleBytes ? ErrorCode::Truncated : ErrorCode::Corrupt,
         "holds " + std::to_string(bytes) + " sample bytes, expected " +
             std::to_string(kSampleBytes));
  std::vector<std::uint16_t> samples(kPixels);
  const auto* p = reinterpret_cast<const unsigned char*>(data.data() + i);
  for (std::size_t k = 0; k < kPixels; ++k)
    samples[k] = std::uint16_t((p[2 * k] << 8) | p[2 * k + 1]);
  return samples;
}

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

struct FrameEntries {
  const TarEntry* depth = nullptr;
  const TarEntry* ab = nullptr;
};

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix.data(), suffix.size()) == 0;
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
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw Error(ErrorCode::FileNotFound, folder, "no such recording folder");
  progress.throwIfCancelled();

  Recording recording;
  const std::string lutPath = joinPath(folder, kLutName);
  recording.lut = readLookUpTable(lutPath);
  const std::string extrinsicsPath = joinPath(folder, kExtrinsicsName);
  recording.rig2cam = parseExtrinsics(readWholeFile(extrinsicsPath), extrinsicsPath);
  const std::string rig2worldPath = joinPath(folder, kRig2WorldName);
  const std::map<std::uint64_t, Eigen::Matrix4d> poses =
      parseRig2World(readWholeFile(rig2worldPath), rig2worldPath, recording.warnings);

  const std::string tarPath = joinPath(folder, kTarName);
  const std::string archive = readWholeFile(tarPath);
  // A recorder that died mid-frame leaves a cut archive: every complete frame is kept.
  const TarIndex index = indexTar(archive, tarPath, /*keepCompleteEntries=*/true);
  if (!index.truncation.empty())
    recording.warnings.push_back(std::string(kTarName) + " is cut short (" + index.truncation +
                                 "); the complete frames before the cut were kept");
  if (!index.endMarker && index.truncation.empty())
    recording.warnings.push_back(std::string(kTarName) +
                                 " has no end-of-archive block (the recorder was not closed?)");

  std::map<std::uint64_t, FrameEntries> entries;
  for (const TarEntry& entry : index.files) {
    const std::size_t slash = entry.name.find_last_of("/\\");
    const std::string base = slash == std::string::npos ? entry.name : entry.name.substr(slash + 1);
    const bool ab = endsWith(base, "_ab.pgm");
    const bool pgm = ab || endsWith(base, ".pgm");
    std::uint64_t timestamp = 0;
    if (!pgm ||
        !parseUint64(std::string_view(base).substr(0, base.size() - (ab ? 7 : 4)), timestamp)) {
      recording.warnings.push_back(std::string(kTarName) + ": ignored entry " + shown(entry.name));
      continue;
    }
    const TarEntry*& slot = ab ? entries[timestamp].ab : entries[timestamp].depth;
    if (slot != nullptr)
      recording.warnings.push_back(std::string(kTarName) + ": entry " + shown(entry.name) +
                                   " repeats an earlier one; the later one is used");
    slot = &entry;
  }

  std::size_t depthFrames = 0, done = 0;
  for (const auto& [timestamp, frameEntries] : entries) {
    progress.update("reading depth frames", double(done++) / double(entries.size()));
    if (frameEntries.depth == nullptr) {
      recording.warnings.push_back(std::string(kTarName) + ": " + std::to_string(timestamp) +
                                   "_ab.pgm has no depth image; ignored");
      continue;
    }
    ++depthFrames;
    const auto pose = poses.find(timestamp);
    if (pose == poses.end()) {
      ++recording.skippedFrames;
      recording.warnings.push_back("frame " + std::to_string(timestamp) + " has no line in " +
                                   kRig2WorldName + "; skipped");
      continue;
    }
    DepthFrame frame;
    frame.timestamp = timestamp;
    const TarEntry& depth = *frameEntries.depth;
    frame.depthMm =
        decodePgm(std::string_view(archive).substr(depth.offset, depth.size), tarPath, depth.name);
    if (frameEntries.ab != nullptr) {
      const TarEntry& ab = *frameEntries.ab;
      frame.activeBrightness =
          decodePgm(std::string_view(archive).substr(ab.offset, ab.size), tarPath, ab.name);
    }
    frame.rig2world = pose->second;
    recording.frames.push_back(std::move(frame));
  }
  if (depthFrames == 0 && !index.truncation.empty())
    throw Error(ErrorCode::Truncated, tarPath,
                "is cut before its first complete depth frame (" + index.truncation + ")");
  if (depthFrames == 0)
    throw Error(ErrorCode::FileUnreadable, tarPath, "holds no depth frames (<timestamp>.pgm)");
  if (recording.frames.empty())
    throw Error(ErrorCode::FileUnreadable, rig2worldPath,
                "none of the " + std::to_string(depthFrames) + " depth frames has a pose");
  progress.update("reading depth frames", 1.0);
  return recording;
}

std::vector<Eigen::Vector3f> readLookUpTable(const std::string& path) {
  return parseLut(readWholeFile(path), path);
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
