#pragma once
// Every pack-preparation parameter, described once: its CLI option, label, unit and range.
// `plumb prepare` builds its options from this list and Plumb Studio its parameter form.

#include <cstdint>
#include <vector>

#include "headset/pack/Pack.h"

namespace plumb {

struct ParameterSpec {
  const char* option;       ///< CLI option name, e.g. "grid".
  const char* description;  ///< English help text (translated in the app).
  const char* unit;         ///< "m", "rays", "" ...
  double minimum;
  double maximum;
  double PackParameters::*real = nullptr;
  int PackParameters::*integer = nullptr;
  std::uint64_t PackParameters::*count = nullptr;
};

const std::vector<ParameterSpec>& packParameterSpecs();
double parameterValue(const PackParameters& parameters, const ParameterSpec& spec);
/// Throws Error(InvalidArgument) when `value` is outside the spec's range.
void setParameterValue(PackParameters& parameters, const ParameterSpec& spec, double value);

}  // namespace plumb
