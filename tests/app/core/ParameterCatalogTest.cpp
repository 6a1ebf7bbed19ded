// The parameter catalogue that feeds `plumb prepare`, Studio's form and the help: every entry
// names exactly one field, its default lies in its range, values round-trip, and a value out of
// range is refused with the option named.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/ParameterCatalog.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

int fieldsNamed(const ParameterSpec& spec) {
  return (spec.real ? 1 : 0) + (spec.integer ? 1 : 0) + (spec.count ? 1 : 0);
}

TEST(ParameterCatalog, EveryEntryNamesOneFieldWithItsDefaultInRange) {
  const PackParameters defaults;
  std::set<std::string> options;
  for (const ParameterSpec& spec : packParameterSpecs()) {
    EXPECT_EQ(fieldsNamed(spec), 1) << spec.option;
    EXPECT_TRUE(options.insert(spec.option).second) << "listed twice: " << spec.option;
    EXPECT_NE(std::string(spec.description), "") << spec.option;
    EXPECT_LT(spec.minimum, spec.maximum) << spec.option;
    const double value = parameterValue(defaults, spec);
    EXPECT_GE(value, spec.minimum) << spec.option;
    EXPECT_LE(value, spec.maximum) << spec.option;
  }
  for (const char* expected : {"grid", "probe", "rays"})
    EXPECT_EQ(options.count(expected), 1u) << expected;
}

TEST(ParameterCatalog, ValuesRoundTripAndOnlyTheirOwnFieldChanges) {
  for (const ParameterSpec& spec : packParameterSpecs()) {
    PackParameters p;
    const double value = spec.real ? 0.5 * (spec.minimum + spec.maximum)
                                   : double(std::uint64_t(0.5 * (spec.minimum + spec.maximum)));
    setParameterValue(p, spec, value);
    EXPECT_DOUBLE_EQ(parameterValue(p, spec), value) << spec.option;
    const PackParameters defaults;
    for (const ParameterSpec& other : packParameterSpecs()) {
      if (std::string(other.option) == spec.option) continue;
      EXPECT_DOUBLE_EQ(parameterValue(p, other), parameterValue(defaults, other))
          << spec.option << " changed " << other.option;
    }
  }
}

TEST(ParameterCatalog, AValueOutOfRangeIsRefusedNamingTheOption) {
  for (const ParameterSpec& spec : packParameterSpecs()) {
    PackParameters p;
    for (double outside : {spec.minimum - 1.0, spec.maximum + 1.0}) {
      try {
        setParameterValue(p, spec, outside);
        ADD_FAILURE() << spec.option << " took " << outside;
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
        EXPECT_NE(e.detail().find(spec.option), std::string::npos) << e.detail();
      }
    }
    EXPECT_DOUBLE_EQ(parameterValue(p, spec), parameterValue(PackParameters{}, spec))
        << spec.option << " was changed by a refused value";
  }
}

}  // namespace
}  // namespace plumb
