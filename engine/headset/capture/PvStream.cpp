#include "headset/capture/PvStream.h"

#include <filesystem>
#include <map>

#include "headset/capture/RecordingText.h"
#include "headset/capture/StreamRecorderTar.h"
#include "headset/common/AtomicFile.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

using namespace recording;

constexpr const char* kPvTar = "PV.tar";

std::optional<std::string> fileEndingWith(const std::string& folder, const std::string& suffix) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return entry.path().string();
  }
  return std::nullopt;
}

std::string frameName(std::uint64_t timestamp) {
  return std::to_string(timestamp) + ".bytes";
}

}  // namespace

Eigen::Matrix4d pvFromCvCamera() {
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = flip(2, 2) = -1;
  return flip;
}

Eigen::Matrix4d PvStream::cvCameraToWorld(std::size_t i) const {
  return frames.at(i).pv2world * pvFromCvCamera();
}

std::optional<PvStream> readPvStream(const std::string& folder) {
  const std::optional<std::string> pvTxt = fileEndingWith(folder, "_pv.txt");
  if (!pvTxt) return std::nullopt;
  const std::string text = readWholeFile(*pvTxt);
  PvStream stream;
  std::size_t lineStart = 0;
  int line = 0;
  while (lineStart < text.size()) {
    std::size_t lineEnd = text.find('\n', lineStart);
    if (lineEnd == std::string::npos) lineEnd = text.size();
    const std::vector<std::string_view> t =
        tokens(std::string_view(text).substr(lineStart, lineEnd - lineStart));
    lineStart = lineEnd + 1;
    ++line;
    if (t.empty()) continue;
    const auto fail = [&](const std::string& what) {
      throw Error(ErrorCode::Corrupt, *pvTxt, "line " + std::to_string(line) + ": " + what);
    };
    if (line == 1) {
      double v[4];
      if (t.size() != 4) fail("expected cx,cy,width,height");
      for (int k = 0; k < 4; ++k)
        if (!parseDouble(t[std::size_t(k)], v[k]))
          fail(shown(t[std::size_t(k)]) + " is not a number");
      stream.cx = v[0];
      stream.cy = v[1];
      stream.width = int(v[2]);
      stream.height = int(v[3]);
      if (stream.width <= 0 || stream.height <= 0 || stream.width > 8192 || stream.height > 8192)
        fail("the image size is not plausible");
      continue;
    }
    if (t.size() != 19) fail("expected ts,fx,fy and 16 numbers");
    PvFrameInfo frame;
    std::string problem;
    if (!parseUint64(t[0], frame.timestamp)) fail(shown(t[0]) + " is not a timestamp");
    if (!parseDouble(t[1], frame.fx) || !parseDouble(t[2], frame.fy) || !(frame.fx > 0) ||
        !(frame.fy > 0))
      fail("the focal lengths are not positive numbers");
    if (!matrixFromTokens(t, 3, frame.pv2world, problem)) fail(problem);
    stream.frames.push_back(frame);
  }
  if (stream.width == 0) throw Error(ErrorCode::Truncated, *pvTxt, "the file is empty");
  if (const std::optional<std::string> qr = fileEndingWith(folder, "_qrcode.txt")) {
    const std::string qrText = readWholeFile(*qr);
    const std::vector<std::string_view> t = tokens(qrText);
    Eigen::Matrix4d pose;
    std::string problem;
    if (t.size() != 16 || !matrixFromTokens(t, 0, pose, problem))
      throw Error(ErrorCode::Corrupt, *qr,
                  "expected 16 numbers" + (problem.empty() ? "" : ": " + problem));
    stream.deviceQrPose = pose;
  }
  return stream;
}

std::vector<std::vector<std::uint8_t>> readPvFramesGrey(const std::string& folder,
                                                        const PvStream& stream) {
  const std::string path = joinPath(folder, kPvTar);
  const FileByteSource archive(path);
  const TarIndex index = indexTar(archive);
  std::map<std::string, const TarEntry*> byName;
  for (const TarEntry& entry : index.files)
    byName[std::filesystem::path(entry.name).filename().string()] = &entry;
  const std::size_t pixels = std::size_t(stream.width) * std::size_t(stream.height);
  std::vector<std::vector<std::uint8_t>> out;
  for (const PvFrameInfo& frame : stream.frames) {
    const std::string wanted = frameName(frame.timestamp);
    const auto found = byName.find(wanted);
    if (found == byName.end())
      throw Error(ErrorCode::Truncated, path, "the archive has no " + wanted);
    const TarEntry& entry = *found->second;
    if (entry.size != pixels * 4)
      throw Error(ErrorCode::Corrupt, path,
                  wanted + " holds " + std::to_string(entry.size) + " bytes, not " +
                      std::to_string(pixels * 4) + " (BGRA8 " + std::to_string(stream.width) +
                      " x " + std::to_string(stream.height) + ")");
    std::vector<std::uint8_t> grey(pixels);
    const std::string image = archive.read(entry.offset, std::size_t(entry.size));
    const auto* bgra = reinterpret_cast<const std::uint8_t*>(image.data());
    for (std::size_t p = 0; p < pixels; ++p)  // Rec. 601 luma
      grey[p] =
          std::uint8_t((29 * bgra[4 * p] + 150 * bgra[4 * p + 1] + 77 * bgra[4 * p + 2]) >> 8);
    out.push_back(std::move(grey));
  }
  return out;
}

void writePvStream(const std::string& folder, const std::string& prefix, const PvStream& stream,
                   const std::vector<std::vector<std::uint8_t>>& greyFrames) {
  if (greyFrames.size() != stream.frames.size())
    throw Error(ErrorCode::InvalidArgument, folder, "one grey image per PV frame is needed");
  const std::size_t pixels = std::size_t(stream.width) * std::size_t(stream.height);
  std::string pvTxt;
  appendNumber(pvTxt, stream.cx);
  pvTxt += ',';
  appendNumber(pvTxt, stream.cy);
  pvTxt += ',' + std::to_string(stream.width) + ',' + std::to_string(stream.height) + '\n';
  TarWriter tar;
  tar.reserve(stream.frames.size() * (pixels * 4 + 1024));
  for (std::size_t i = 0; i < stream.frames.size(); ++i) {
    const PvFrameInfo& f = stream.frames[i];
    if (greyFrames[i].size() != pixels)
      throw Error(ErrorCode::InvalidArgument, folder, "a PV frame is not width x height");
    pvTxt += std::to_string(f.timestamp) + ',';
    appendNumber(pvTxt, f.fx);
    pvTxt += ',';
    appendNumber(pvTxt, f.fy);
    pvTxt += ',';
    appendMatrix(pvTxt, f.pv2world);
    pvTxt += '\n';
    std::string bgra(pixels * 4, '\0');
    for (std::size_t p = 0; p < pixels; ++p) {
      bgra[4 * p] = bgra[4 * p + 1] = bgra[4 * p + 2] = char(greyFrames[i][p]);
      bgra[4 * p + 3] = char(255);
    }
    tar.add(frameName(f.timestamp), bgra);
  }
  writeFileAtomically(joinPath(folder, kPvTar), tar.finish());
  writeFileAtomically(joinPath(folder, (prefix + "_pv.txt").c_str()), pvTxt);
  if (stream.deviceQrPose) {
    std::string qr;
    appendMatrix(qr, *stream.deviceQrPose);
    qr += '\n';
    writeFileAtomically(joinPath(folder, (prefix + "_qrcode.txt").c_str()), qr);
  }
}

}  // namespace plumb
