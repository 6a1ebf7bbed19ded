#include "headset/features/EdgeAwareDecimation.h"

namespace plumb {

std::vector<std::uint32_t> selectEdgePoints(const std::vector<float>& surfaceVariation, float tau) {
  std::vector<std::uint32_t> kept;
  for (std::uint32_t i = 0; i < surfaceVariation.size(); ++i) {
    if (surfaceVariation[i] > tau) kept.push_back(i);
  }
  return kept;
}

}  // namespace plumb
