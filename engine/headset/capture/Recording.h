#pragma once
// A StreamRecorder recording (microsoft/HoloLens2ForCV, Samples/StreamRecorder): the Long Throw
// depth frames with their poses, the per-pixel ray table and the rig -> camera extrinsics.
//
// Folder layout, as the StreamRecorder writes it (other files in the folder are ignored):
//   "Depth Long Throw.tar"             per frame <ts>.pgm (depth) and optional <ts>_ab.pgm (active
//                                      brightness): PGM "P5\n320 288\n65535\n", big-endian uint16.
//   "Depth Long Throw_lut.bin"         float32 little-endian, 288 x 320 x 3 (rows outer).
//   "Depth Long Throw_extrinsics.txt"  16 numbers, one line, rig -> camera.
//   "Depth Long Throw_rig2world.txt"   per frame "ts,m11,m21,m31,m41,m12,...,m44": the WinRT
//                                      float4x4 (row-vector convention) written column by column.
//                                      Read row-major into a 4x4, these 16 numbers are the
//                                      column-vector matrix with the translation in the last
//                                      column. The extrinsics are read the same way.
// Timestamps are FILETIME: 100 ns units since 1601-01-01 UTC. World frame: WinRT, right-handed,
// Y up, metres. A point of pixel (x, y): p_cam = (depthMm / 1000) * lut[y * 320 + x].

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "headset/common/Progress.h"

namespace plumb {

constexpr int kLongThrowWidth = 320;
constexpr int kLongThrowHeight = 288;

struct DepthFrame {
  std::uint64_t timestamp = 0;                  ///< FILETIME, 100 ns units since 1601-01-01 UTC.
  std::vector<std::uint16_t> depthMm;           ///< 320 x 288, row-major, radial mm; 0 = invalid.
  std::vector<std::uint16_t> activeBrightness;  ///< Same size, or empty when the _ab.pgm is absent.
  /// Rig -> world, column-vector matrix (translation in the last column), metres.
  Eigen::Matrix4d rig2world = Eigen::Matrix4d::Identity();
};

struct Recording {
  /// 320 x 288 unit rays, camera frame (+x right, +y down, +z forward), row-major (rows outer).
  std::vector<Eigen::Vector3f> lut;
  /// Rig -> camera, column-vector matrix, from "Depth Long Throw_extrinsics.txt".
  Eigen::Matrix4d rig2cam = Eigen::Matrix4d::Identity();
  std::vector<DepthFrame> frames;  ///< In timestamp order.
  /// Depth frames left out when reading because no rig2world line has their timestamp.
  std::size_t skippedFrames = 0;
  /// What the reader tolerated (skipped frames, ignored tar entries, ...), one line each.
  std::vector<std::string> warnings;

  /// Camera -> world of frame `frame`: rig2world * inverse(rig2cam). Throws
  /// Error(InvalidArgument) when `frame` is out of range.
  Eigen::Matrix4d cameraToWorld(std::size_t frame) const;
};

/// Reads the StreamRecorder folder `folder` (layout above) whole, every frame in memory (about
/// 370 KB a frame with its AB image); RecordingReader reads one frame at a time instead, for
/// work that need not hold them all. Reports "reading depth frames" per frame through
/// `progress` and throws Error(Cancelled) when it is cancelled.
///
/// Frames whose timestamp has no rig2world line are skipped, counted in `skippedFrames` and
/// noted in `warnings`. Throws Error naming the exact file and the problem for: a missing folder
/// or file (FileNotFound), a truncated tar or PGM (Truncated), a tar with a bad header checksum or
/// field, a PGM with a wrong header, a LUT of the wrong size, unparsable extrinsics or rig2world
/// lines (Corrupt or Truncated), and a recording without frames (FileUnreadable). It never
/// crashes on any input bytes, and reads an archive by its headers, so that an entry that
/// declares gigabytes is skipped unread.
Recording readRecording(const std::string& folder, const Progress& progress = {});

/// Reads a "Depth Long Throw_lut.bin" on its own (320 x 288 rays, as in Recording::lut).
/// Throws Error naming the file when it is missing, truncated or too long.
std::vector<Eigen::Vector3f> readLookUpTable(const std::string& path);

/// Writes `recording` in the layout above into `folder` (created when needed), frames in
/// timestamp order, through RecordingWriter: a ustar tar of 512-byte blocks with correct
/// checksums, big-endian PGMs, a little-endian LUT and text files whose numbers read back
/// exactly (shortest round-trip form). Each file is written atomically.
/// Throws Error(InvalidArgument) when the LUT or an image has the wrong size, when two frames
/// share a timestamp or when there are no frames, and Error(WriteFailed) when writing fails.
void writeRecording(const Recording& recording, const std::string& folder);

}  // namespace plumb
