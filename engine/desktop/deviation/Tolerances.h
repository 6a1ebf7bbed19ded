#pragma once
// Construction tolerances by element type: the limit of an element's position deviation and of
// its flatness, after DIN 18202 (FIELD-FACTS.md) or a custom preset.
//
// DIN 18202 Table 1 gives the limit deviation of a position by the nominal size it is measured
// over (in plan, or in elevation for floors and ceilings); Plumb takes an element's largest
// extent as that size. Table 3 gives flatness as the largest gap under a straightedge whose
// supports are a given spacing apart; between the tabulated spacings the limit is interpolated
// linearly, as the standard does.
//
// Built-in presets:
//   din18202           walls, columns, beams: plan limits, unfinished-wall flatness;
//                      slabs: elevation limits, finished-floor flatness.
//   din18202-finished  as din18202, with finished-wall flatness.
//   din18202-high      as din18202, with the higher-demand finished-wall flatness.
// Other element types (ducts, pipes, doors, ...) lie outside DIN 18202: they get the preset's
// default limit (20 mm) and no flatness check.
//
// A custom preset is a JSON file:
//   {"name": "strict walls",
//    "rules": [{"type": "IfcWall", "positionM": 0.008,
//               "flatness": [[0.1, 0.002], [1, 0.004], [4, 0.008]]},
//              {"type": "IfcSlab", "position": "din18202-elevation"}],
//    "default": {"positionM": 0.02}}
// A rule's type matches that IFC type and its subtypes by prefix (IfcWall matches
// IfcWallStandardCase); the first matching rule wins.

#include <string>
#include <utility>
#include <vector>

namespace plumb {

/// Straightedge support spacing (m) to the largest allowed gap (m), by increasing spacing.
using FlatnessTable = std::vector<std::pair<double, double>>;

enum class PositionBasis { Fixed, Din18202Plan, Din18202Elevation };

struct ToleranceRule {
  std::string type;  ///< IFC type prefix; empty matches everything (the default rule).
  PositionBasis basis = PositionBasis::Fixed;
  double positionM = 0.02;  ///< For PositionBasis::Fixed.
  FlatnessTable flatness;   ///< Empty: no flatness check.
};

struct TolerancePreset {
  std::string name;
  std::vector<ToleranceRule> rules;
  ToleranceRule fallback;
};

/// What one element must meet.
struct ElementTolerance {
  PositionBasis positionBasis = PositionBasis::Fixed;
  double positionM = 0.02;
  FlatnessTable flatness;
  std::string basis;  ///< "DIN 18202 Table 1, plan, 3-6 m", "custom", ...
};

/// DIN 18202 Table 1 limit deviations (m) by nominal size (m).
double din18202PlanLimitM(double nominalSizeM);
double din18202ElevationLimitM(double nominalSizeM);
/// Table 3 rows.
const FlatnessTable& din18202UnfinishedWalls();
const FlatnessTable& din18202FinishedWalls();
const FlatnessTable& din18202FinishedWallsHigh();
const FlatnessTable& din18202FinishedFloors();
/// The gap allowed at `spacingM`, interpolated; beyond the table, its last value.
double flatnessLimitM(const FlatnessTable& table, double spacingM);

std::vector<std::string> builtInTolerancePresets();
/// A built-in preset by name, or a custom preset read from the JSON file at `nameOrPath`.
/// Throws Error naming the file (or listing the built-in names) when it cannot.
TolerancePreset tolerancePreset(const std::string& nameOrPath);

ElementTolerance toleranceFor(const TolerancePreset& preset, const std::string& ifcType,
                              double nominalSizeM);

}  // namespace plumb
