#include "headset/capture/RecordingWriter.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "headset/capture/RecordingText.h"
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

std::string encodeLut(const std::vector<Eigen::Vector3f>& rays) {
  std::string lut(kLutBytes, '\0');
  for (std::size_t i = 0; i < kPixels; ++i) {
    for (int c = 0; c < 3; ++c) {
      std::uint32_t u;
      const float f = rays[i][c];
      std::memcpy(&u, &f, sizeof(u));
      for (int b = 0; b < 4; ++b)
        lut[(i * 3 + std::size_t(c)) * 4 + std::size_t(b)] = char(u >> (8 * b));
    }
  }
  return lut;
}

/// Unix seconds of a FILETIME, 0 before 1970.
std::uint64_t unixSeconds(std::uint64_t filetime) {
  constexpr std::uint64_t kEpochDifferenceS = 11644473600ull;
  const std::uint64_t s = filetime / 10000000ull;
  return s > kEpochDifferenceS ? s - kEpochDifferenceS : 0;
}

/// `folder`, created when needed, after the checks that need no file.
const std::string& preparedFolder(const std::string& folder,
                                  const std::vector<Eigen::Vector3f>& lut,
                                  const Eigen::Matrix4d& rig2cam) {
  if (lut.size() != kPixels)
    throw Error(ErrorCode::InvalidArgument, {},
                "the LUT has " + std::to_string(lut.size()) + " rays, expected 92160");
  if (!rig2cam.allFinite())
    throw Error(ErrorCode::InvalidArgument, {}, "the extrinsics are not finite");
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw Error(ErrorCode::WriteFailed, folder,
                ec ? ec.message() : std::string("cannot create the folder"));
  return folder;
}

}  // namespace

RecordingWriter::RecordingWriter(const std::string& folder, std::vector<Eigen::Vector3f> lut,
                                 const Eigen::Matrix4d& rig2cam)
    : folder_(preparedFolder(folder, lut, rig2cam)),
      lut_(std::move(lut)),
      rig2cam_(rig2cam),
      tarFile_(joinPath(folder_, kTarName)),
      poseFile_(joinPath(folder_, kRig2WorldName)) {}

RecordingWriter::~RecordingWriter() = default;

void RecordingWriter::add(const DepthFrame& frame) {
  const std::string ts = std::to_string(frame.timestamp);
  const std::string which = "frame " + ts + ": ";
  if (frame.depthMm.size() != kPixels)
    throw Error(ErrorCode::InvalidArgument, {}, which + "the depth image is not 320 x 288");
  if (!frame.activeBrightness.empty() && frame.activeBrightness.size() != kPixels)
    throw Error(ErrorCode::InvalidArgument, {}, which + "the AB image is not 320 x 288");
  if (!frame.rig2world.allFinite())
    throw Error(ErrorCode::InvalidArgument, {}, which + "rig2world is not finite");
  if (frames_ > 0 && frame.timestamp <= lastTimestamp_)
    throw Error(ErrorCode::InvalidArgument, {},
                which + (frame.timestamp == lastTimestamp_
                             ? std::string("two frames share a timestamp")
                             : "the frame comes after frame " + std::to_string(lastTimestamp_)));
  const std::uint64_t mtime = unixSeconds(frame.timestamp);
  tar_.add(ts + ".pgm", encodePgm(frame.depthMm), mtime);
  if (!frame.activeBrightness.empty())
    tar_.add(ts + "_ab.pgm", encodePgm(frame.activeBrightness), mtime);
  tarFile_.append(tar_.drain());
  std::string line = ts + ',';
  appendMatrix(line, frame.rig2world);
  line += '\n';
  poseFile_.append(line);
  lastTimestamp_ = frame.timestamp;
  ++frames_;
}

void RecordingWriter::finish() {
  if (frames_ == 0) throw Error(ErrorCode::InvalidArgument, {}, "the recording has no frames");
  tarFile_.append(tar_.finish());
  std::string extrinsics;
  appendMatrix(extrinsics, rig2cam_);
  extrinsics += '\n';
  writeFileAtomically(joinPath(folder_, kLutName), encodeLut(lut_));
  writeFileAtomically(joinPath(folder_, kExtrinsicsName), extrinsics);
  tarFile_.commit();
  poseFile_.commit();
}

void writeRecording(const Recording& recording, const std::string& folder) {
  if (recording.frames.empty())
    throw Error(ErrorCode::InvalidArgument, {}, "the recording has no frames");
  std::vector<const DepthFrame*> inOrder;
  for (const DepthFrame& frame : recording.frames) inOrder.push_back(&frame);
  std::stable_sort(inOrder.begin(), inOrder.end(), [](const DepthFrame* a, const DepthFrame* b) {
    return a->timestamp < b->timestamp;
  });
  RecordingWriter writer(folder, recording.lut, recording.rig2cam);
  for (const DepthFrame* frame : inOrder) writer.add(*frame);
  writer.finish();
}

}  // namespace plumb
