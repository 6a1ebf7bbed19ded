#include "headset/capture/RecordingReader.h"

#include <cstring>
#include <filesystem>
#include <map>
#include <string_view>

#include "headset/capture/RecordingText.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using namespace recording;

/// A Long Throw PGM: its samples and a header, with room for comments.
constexpr std::uint64_t kMaxPgmBytes = kSampleBytes + 4096;
/// One line of 16 numbers a frame: 64 MiB is more than 14 hours at 5 fps.
constexpr std::uint64_t kMaxRig2WorldBytes = 64ull << 20;
constexpr std::uint64_t kMaxExtrinsicsBytes = 64ull << 10;

// ---- Reading the parts ----------------------------------------------------------------------

/// The whole of a small file, refused unread when it is larger than `maxBytes`.
std::string readSmall(const ByteSource& source, std::uint64_t maxBytes) {
  if (source.size() > maxBytes)
    throw Error(ErrorCode::Corrupt, source.label(),
                "holds " + std::to_string(source.size()) + " bytes, more than such a file can (" +
                    std::to_string(maxBytes) + ")");
  return source.read(0, std::size_t(source.size()));
}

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

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix.data(), suffix.size()) == 0;
}

struct FrameEntries {
  std::optional<TarEntry> depth, ab;
};

/// The archive's depth and AB images by timestamp. Entries that are not "<ts>.pgm" or
/// "<ts>_ab.pgm" are noted and ignored; a repeated entry replaces the earlier one.
std::map<std::uint64_t, FrameEntries> imagesByTimestamp(const TarIndex& index,
                                                        std::vector<std::string>& warnings) {
  std::map<std::uint64_t, FrameEntries> entries;
  for (const TarEntry& entry : index.files) {
    const std::size_t slash = entry.name.find_last_of("/\\");
    const std::string base = slash == std::string::npos ? entry.name : entry.name.substr(slash + 1);
    const bool ab = endsWith(base, "_ab.pgm");
    const bool pgm = ab || endsWith(base, ".pgm");
    std::uint64_t timestamp = 0;
    if (!pgm ||
        !parseUint64(std::string_view(base).substr(0, base.size() - (ab ? 7 : 4)), timestamp)) {
      warnings.push_back(std::string(kTarName) + ": ignored entry " + shown(entry.name));
      continue;
    }
    std::optional<TarEntry>& slot = ab ? entries[timestamp].ab : entries[timestamp].depth;
    if (slot)
      warnings.push_back(std::string(kTarName) + ": entry " + shown(entry.name) +
                         " repeats an earlier one; the later one is used");
    slot = entry;
  }
  return entries;
}

std::string fileOf(const RecordingBytes& bytes, const char* name) {
  return joinPath(bytes.folder, name);
}

}  // namespace

RecordingReader::RecordingReader(const std::string& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw Error(ErrorCode::FileNotFound, folder, "no such recording folder");
  const FileByteSource lut(joinPath(folder, kLutName));
  const FileByteSource extrinsics(joinPath(folder, kExtrinsicsName));
  const FileByteSource rig2world(joinPath(folder, kRig2WorldName));
  tar_ = std::make_unique<FileByteSource>(joinPath(folder, kTarName));
  open(lut, extrinsics, rig2world);
}

RecordingReader::RecordingReader(const RecordingBytes& bytes) {
  const MemoryByteSource lut(bytes.lut, fileOf(bytes, kLutName));
  const MemoryByteSource extrinsics(bytes.extrinsics, fileOf(bytes, kExtrinsicsName));
  const MemoryByteSource rig2world(bytes.rig2world, fileOf(bytes, kRig2WorldName));
  tar_ = std::make_unique<MemoryByteSource>(bytes.depthTar, fileOf(bytes, kTarName));
  open(lut, extrinsics, rig2world);
}

RecordingReader::~RecordingReader() = default;
RecordingReader::RecordingReader(RecordingReader&&) noexcept = default;
RecordingReader& RecordingReader::operator=(RecordingReader&&) noexcept = default;

void RecordingReader::open(const ByteSource& lut, const ByteSource& extrinsics,
                           const ByteSource& rig2world) {
  lut_ = parseLut(readSmall(lut, kLutBytes), lut.label());
  rig2cam_ = parseExtrinsics(readSmall(extrinsics, kMaxExtrinsicsBytes), extrinsics.label());
  const std::map<std::uint64_t, Eigen::Matrix4d> poses =
      parseRig2World(readSmall(rig2world, kMaxRig2WorldBytes), rig2world.label(), warnings_);

  // A recorder that died mid-frame leaves a cut archive: every complete frame is kept.
  const TarIndex index = indexTar(*tar_, /*keepCompleteEntries=*/true);
  if (!index.truncation.empty())
    warnings_.push_back(std::string(kTarName) + " is cut short (" + index.truncation +
                        "); the complete frames before the cut were kept");
  if (!index.endMarker && index.truncation.empty())
    warnings_.push_back(std::string(kTarName) +
                        " has no end-of-archive block (the recorder was not closed?)");

  std::size_t depthFrames = 0;
  for (const auto& [timestamp, images] : imagesByTimestamp(index, warnings_)) {
    if (!images.depth) {
      warnings_.push_back(std::string(kTarName) + ": " + std::to_string(timestamp) +
                          "_ab.pgm has no depth image; ignored");
      continue;
    }
    ++depthFrames;
    const auto pose = poses.find(timestamp);
    if (pose == poses.end()) {
      ++skippedFrames_;
      warnings_.push_back("frame " + std::to_string(timestamp) + " has no line in " +
                          kRig2WorldName + "; skipped");
      continue;
    }
    frames_.push_back({timestamp, pose->second, *images.depth, images.ab});
  }
  if (depthFrames == 0 && !index.truncation.empty())
    throw Error(ErrorCode::Truncated, tar_->label(),
                "is cut before its first complete depth frame (" + index.truncation + ")");
  if (depthFrames == 0)
    throw Error(ErrorCode::FileUnreadable, tar_->label(),
                "holds no depth frames (<timestamp>.pgm)");
  if (frames_.empty())
    throw Error(ErrorCode::FileUnreadable, rig2world.label(),
                "none of the " + std::to_string(depthFrames) + " depth frames has a pose");
}

const RecordingReader::FrameIndex& RecordingReader::indexOf(std::size_t frame) const {
  if (frame >= frames_.size())
    throw Error(ErrorCode::InvalidArgument, tar_->label(),
                "frame " + std::to_string(frame) + " of a recording with " +
                    std::to_string(frames_.size()) + " frames");
  return frames_[frame];
}

std::uint64_t RecordingReader::timestamp(std::size_t frame) const {
  return indexOf(frame).timestamp;
}

const Eigen::Matrix4d& RecordingReader::rig2world(std::size_t frame) const {
  return indexOf(frame).rig2world;
}

std::vector<std::uint16_t> RecordingReader::readImage(const TarEntry& entry) const {
  if (entry.size > kMaxPgmBytes)
    throw Error(ErrorCode::Corrupt, tar_->label(),
                "entry '" + entry.name + "': holds " + std::to_string(entry.size) +
                    " bytes, more than a 320 x 288 16-bit image can (" +
                    std::to_string(kMaxPgmBytes) + ")");
  return decodePgm(tar_->read(entry.offset, std::size_t(entry.size)), tar_->label(), entry.name);
}

DepthFrame RecordingReader::frame(std::size_t frame) const {
  const FrameIndex& index = indexOf(frame);
  DepthFrame out;
  out.timestamp = index.timestamp;
  out.rig2world = index.rig2world;
  out.depthMm = readImage(index.depth);
  if (index.activeBrightness) out.activeBrightness = readImage(*index.activeBrightness);
  return out;
}

Recording RecordingReader::readAll(const Progress& progress) const {
  Recording recording;
  recording.lut = lut_;
  recording.rig2cam = rig2cam_;
  recording.skippedFrames = skippedFrames_;
  recording.warnings = warnings_;
  recording.frames.reserve(frames_.size());
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    progress.update("reading depth frames", double(i) / double(frames_.size()));
    recording.frames.push_back(frame(i));
  }
  progress.update("reading depth frames", 1.0);
  return recording;
}

std::vector<Eigen::Vector3f> readLookUpTable(const std::string& path) {
  const FileByteSource source(path);
  return parseLut(readSmall(source, kLutBytes), path);
}

}  // namespace plumb
