#pragma once
// Agreement between two labelings of the same items (Hubert & Arabie 1985): 1 for identical
// partitions, about 0 for chance. Items whose label is negative in either labeling are left out.

#include <cstdint>
#include <vector>

namespace plumb {

double adjustedRandIndex(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b);

}  // namespace plumb
