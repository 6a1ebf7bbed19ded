#pragma once
// The photo/video (PV) camera stream of a StreamRecorder recording, where QR markers are seen:
//   "<dt>_pv.txt"      line 1 "cx,cy,width,height"; then per frame "ts,fx,fy," and the 16
//                      numbers of PV camera -> world (read row-major: the column-vector matrix).
//                      The PV camera frame is the WinRT camera's: +x right, +y up, looking along
//                      -z.
//   "PV.tar"           per frame "<ts>.bytes": raw BGRA8, width x height, rows top first.
//   "<dt>_qrcode.txt"  optional: 16 numbers, the pose (code -> world) the device's QR API
//                      reported for the code it saw.
// A recording without PV files has no PV stream; nothing else depends on it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace plumb {

struct PvFrameInfo {
  std::uint64_t timestamp = 0;  ///< FILETIME, as the depth frames'.
  double fx = 0, fy = 0;        ///< Focal lengths, pixels.
  Eigen::Matrix4d pv2world = Eigen::Matrix4d::Identity();
};

struct PvStream {
  int width = 0, height = 0;
  double cx = 0, cy = 0;  ///< Principal point, pixels.
  std::vector<PvFrameInfo> frames;
  std::optional<Eigen::Matrix4d> deviceQrPose;  ///< From "<dt>_qrcode.txt".

  /// Frame `i`'s camera -> world in OpenCV's camera axes (x right, y down, z forward).
  Eigen::Matrix4d cvCameraToWorld(std::size_t i) const;
};

/// The flip between the PV camera's axes (WinRT: y up, looking along -z) and OpenCV's (y down,
/// looking along +z); it is its own inverse.
Eigen::Matrix4d pvFromCvCamera();

/// The PV stream of the recording in `folder`, or nothing when it has no "*_pv.txt". Throws
/// Error naming the file for a malformed pv.txt or qrcode.txt.
std::optional<PvStream> readPvStream(const std::string& folder);

/// The grey pixels (width x height, row by row) of every frame, read from "PV.tar" (held in
/// memory while it is read). Throws Error naming the archive when it is missing or damaged,
/// lacks a frame, or holds a frame whose size is not width x height x 4.
std::vector<std::vector<std::uint8_t>> readPvFramesGrey(const std::string& folder,
                                                        const PvStream& stream);

/// Writes the stream's files into `folder` (which must exist): "<prefix>_pv.txt", "PV.tar"
/// with each frame's grey pixels stored as BGRA8, and "<prefix>_qrcode.txt" when the stream
/// has a device pose. `greyFrames[i]` belongs to `stream.frames[i]`. Each file atomically.
void writePvStream(const std::string& folder, const std::string& prefix, const PvStream& stream,
                   const std::vector<std::vector<std::uint8_t>>& greyFrames);

}  // namespace plumb
