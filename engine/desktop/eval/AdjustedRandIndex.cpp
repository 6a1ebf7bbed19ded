#include "desktop/eval/AdjustedRandIndex.h"

#include <map>
#include <stdexcept>

namespace plumb {
namespace {

double pairs(double n) {
  return n * (n - 1) / 2;
}

}  // namespace

double adjustedRandIndex(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("labelings differ in size");
  std::map<std::pair<std::int32_t, std::int32_t>, double> joint;
  std::map<std::int32_t, double> rows, cols;
  double n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] < 0 || b[i] < 0) continue;
    joint[{a[i], b[i]}] += 1;
    rows[a[i]] += 1;
    cols[b[i]] += 1;
    n += 1;
  }
  if (n < 2) return 0.0;
  double index = 0, sumRows = 0, sumCols = 0;
  for (const auto& [key, count] : joint) index += pairs(count);
  for (const auto& [key, count] : rows) sumRows += pairs(count);
  for (const auto& [key, count] : cols) sumCols += pairs(count);
  const double expected = sumRows * sumCols / pairs(n);
  const double maximum = 0.5 * (sumRows + sumCols);
  if (maximum == expected) return 1.0;  // both labelings put everything in one group
  return (index - expected) / (maximum - expected);
}

}  // namespace plumb
