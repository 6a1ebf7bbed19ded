// libFuzzer target: the headset's pack reader must reject any input with plumb::Error and
// never crash, hang, read out of bounds or hold more bytes than the input (amplification). Build
// with the `fuzz` preset (clang).

#include <cstddef>
#include <cstdint>

#include "headset/common/Error.h"
#include "headset/pack/PackReader.h"

namespace {

// The bytes a read pack holds in its arrays: never more than the file, however its manifest
// points them (arrays may not share bytes).
std::size_t loadedBytes(const plumb::Pack& pack) {
  std::size_t total = 0;
  for (const plumb::PackWorkspace& ws : pack.workspaces) {
    total += ws.probes.size() * sizeof(plumb::Vec3f);
    for (const plumb::PackLevel& level : ws.levels)
      total += (level.points.size() + level.normals.size()) * sizeof(plumb::Vec3f) +
               level.elements.size() * sizeof(std::uint32_t) + level.fpfh.size();
  }
  return total;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const bool verifyHash : {true, false}) {
    try {
      const plumb::Pack pack = plumb::readPackBytes(data, size, "fuzz.plumbpack", verifyHash);
      if (loadedBytes(pack) > size) __builtin_trap();  // amplification
    } catch (const plumb::Error&) {
    }
  }
  return 0;
}
