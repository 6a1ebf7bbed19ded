// libFuzzer target: the headset's pack reader must reject any input with plumb::Error and
// never crash, hang or read out of bounds. Build with the `fuzz` preset (clang).

#include <cstddef>
#include <cstdint>

#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const bool verifyHash : {true, false}) {
    try {
      plumb::readPackBytes(data, size, "fuzz.plumbpack", verifyHash);
    } catch (const plumb::Error&) {
    }
  }
  return 0;
}
