#pragma once
// Deterministic random source of the synthetic building generator. std::mt19937_64 produces the
// same sequence with every standard library, but the std distributions do not, so the mappings
// to ranges are our own.

#include <cstdint>
#include <random>
#include <string>

namespace plumb {
namespace synth {

class SynthRandom {
 public:
  explicit SynthRandom(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t next() { return engine_(); }
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform integer in [lo, hi], both included; lo when hi <= lo.
  int uniformInt(int lo, int hi);
  /// Uniform in [loMm, hiMm] on the grid lo + k * stepMm; lo when hi <= lo.
  int uniformMm(int loMm, int hiMm, int stepMm = 10);
  bool chance(double probability) { return uniform() < probability; }
  /// A 22-character IFC GlobalId: 128 random bits in the IFC base64 alphabet, first char 0-3.
  std::string ifcGlobalId();

 private:
  std::mt19937_64 engine_;
};

}  // namespace synth
}  // namespace plumb
