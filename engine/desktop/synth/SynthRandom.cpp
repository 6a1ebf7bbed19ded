#include "desktop/synth/SynthRandom.h"

namespace plumb {
namespace synth {
namespace {

constexpr char kIfcBase64[] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";

/// Six bits of the 128-bit number (hi, lo) starting at bit `pos` (0 = least significant).
unsigned sixBits(std::uint64_t hi, std::uint64_t lo, int pos) {
  if (pos >= 64) return unsigned((hi >> (pos - 64)) & 63u);
  if (pos + 6 <= 64) return unsigned((lo >> pos) & 63u);
  return unsigned(((lo >> pos) | (hi << (64 - pos))) & 63u);
}

}  // namespace

double SynthRandom::uniform() {
  return double(next() >> 11) * (1.0 / 9007199254740992.0);
}

int SynthRandom::uniformInt(int lo, int hi) {
  if (hi <= lo) return lo;
  const std::uint64_t span = std::uint64_t(std::int64_t(hi) - std::int64_t(lo)) + 1;
  return int(std::int64_t(lo) + std::int64_t(next() % span));
}

int SynthRandom::uniformMm(int loMm, int hiMm, int stepMm) {
  if (hiMm <= loMm || stepMm <= 0) return loMm;
  return loMm + stepMm * uniformInt(0, (hiMm - loMm) / stepMm);
}

std::string SynthRandom::ifcGlobalId() {
  const std::uint64_t hi = next();
  const std::uint64_t lo = next();
  std::string id(22, '0');
  id[0] = kIfcBase64[hi >> 62];  // The top 2 bits: 0-3.
  for (int k = 1; k < 22; ++k) id[k] = kIfcBase64[sixBits(hi, lo, 126 - 6 * k)];
  return id;
}

}  // namespace synth
}  // namespace plumb
