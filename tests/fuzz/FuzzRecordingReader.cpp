// libFuzzer target: the recording reader must reject any input with plumb::Error and never
// crash, hang, read out of bounds or hold more than the input asks for. Build with the `fuzz`
// preset (clang).
//
// An input is the recording's files end to end: 2 bytes (little-endian) give the extrinsics'
// length, 3 bytes the poses' length, then the extrinsics, the poses and the depth archive. The
// ray table is a fixed valid one (only its size is checked). tools/fuzz/recording-seeds.py
// writes seeds in this form.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "headset/capture/RecordingReader.h"
#include "headset/common/Error.h"

namespace {

std::size_t littleEndian(const std::uint8_t* data, std::size_t bytes) {
  std::size_t value = 0;
  for (std::size_t i = bytes; i-- > 0;) value = (value << 8) | data[i];
  return value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string lut(std::size_t(plumb::kLongThrowWidth) * plumb::kLongThrowHeight * 12,
                               '\0');
  if (size < 5) return 0;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::size_t at = 5;
  const auto part = [&](std::size_t length) {
    const std::string_view p = input.substr(at, length);
    at += p.size();
    return p;
  };
  plumb::RecordingBytes bytes;
  bytes.lut = lut;
  bytes.extrinsics = part(littleEndian(data, 2));
  bytes.rig2world = part(littleEndian(data + 2, 3));
  bytes.depthTar = input.substr(at);
  try {
    const plumb::RecordingReader reader(bytes);
    // Every frame has a header of its own in the archive: no more frames than blocks.
    if (reader.frameCount() > bytes.depthTar.size() / 512) __builtin_trap();
    // A warning needs a line or an entry of its own.
    if (reader.warnings().size() > size / 8 + 4) __builtin_trap();
    for (std::size_t i = 0; i < reader.frameCount(); ++i) {
      try {
        const plumb::DepthFrame frame = reader.frame(i);
        if (frame.depthMm.size() != plumb::kLongThrowWidth * plumb::kLongThrowHeight)
          __builtin_trap();
      } catch (const plumb::Error&) {
      }
    }
  } catch (const plumb::Error&) {
  }
  return 0;
}
