#pragma once
// What the readers and writers of a StreamRecorder recording's files share: the files' names,
// whole-file reads with errors that name the file, and the text numbers of its pose files (16
// numbers read row-major, written in their shortest exact form).

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "headset/capture/Recording.h"

namespace plumb::recording {

// The Long Throw files of a recording folder, and their sizes (see Recording.h).
constexpr const char* kTarName = "Depth Long Throw.tar";
constexpr const char* kLutName = "Depth Long Throw_lut.bin";
constexpr const char* kExtrinsicsName = "Depth Long Throw_extrinsics.txt";
constexpr const char* kRig2WorldName = "Depth Long Throw_rig2world.txt";
constexpr std::size_t kPixels = std::size_t(kLongThrowWidth) * kLongThrowHeight;
constexpr std::size_t kLutBytes = kPixels * 3 * sizeof(float);
constexpr std::size_t kSampleBytes = kPixels * 2;

std::string joinPath(const std::string& folder, const char* name);
/// Throws Error(FileNotFound / FileUnreadable) naming `path`.
std::string readWholeFile(const std::string& path);

/// The tokens of `text` between commas and white space (runs of separators count as one).
std::vector<std::string_view> tokens(std::string_view text);
bool parseDouble(std::string_view token, double& value);
bool parseUint64(std::string_view token, std::uint64_t& value);
/// `token` quoted for an error message (at most 40 characters, control bytes as '?').
std::string shown(std::string_view token);
/// Shortest text that reads back as exactly `value`.
void appendNumber(std::string& out, double value);
/// The 16 numbers from `first` read row-major into a 4x4 (see Recording.h for why this is the
/// column-vector matrix). False and `problem` set when one is not a number.
bool matrixFromTokens(const std::vector<std::string_view>& t, std::size_t first, Eigen::Matrix4d& m,
                      std::string& problem);
void appendMatrix(std::string& out, const Eigen::Matrix4d& m);

}  // namespace plumb::recording
