#include "core/ParameterCatalog.h"

#include <QtGlobal>
#include <cmath>
#include <cstdio>
#include <string>

#include "headset/common/Error.h"

namespace plumb {
namespace {

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

const std::vector<ParameterSpec>& packParameterSpecs() {
  using P = PackParameters;
  static const std::vector<ParameterSpec> specs = {
      {"grid",
       QT_TRANSLATE_NOOP("ParameterCatalog", "Coarse cell size for the geometry-presence filter"),
       "m", 0.5, 100, &P::gridM},
      {"probe", QT_TRANSLATE_NOOP("ParameterCatalog", "Probe lattice spacing"), "m", 0.05, 10,
       &P::probeM},
      {"rays", QT_TRANSLATE_NOOP("ParameterCatalog", "Rays cast per probe for the inner shell"),
       "rays", 6, 100000, nullptr, &P::rays},
      {"base", QT_TRANSLATE_NOOP("ParameterCatalog", "Base voxel size (ICP level)"), "m", 0.005, 2,
       &P::baseM},
      {"fine", QT_TRANSLATE_NOOP("ParameterCatalog", "Fine voxel size (precision RANSAC level)"),
       "m", 0.005, 4, &P::fineM},
      {"coarse", QT_TRANSLATE_NOOP("ParameterCatalog", "Coarse voxel size (room search level)"),
       "m", 0.005, 8, &P::coarseM},
      {"normal-radius",
       QT_TRANSLATE_NOOP("ParameterCatalog", "Normal radius as a multiple of the level's voxel"),
       "x voxel", 0.5, 20, &P::normalRadiusFactor},
      {"normal-neighbors",
       QT_TRANSLATE_NOOP("ParameterCatalog", "Nearest points used for a normal"), "points", 3, 1000,
       nullptr, &P::normalMaxNeighbors},
      {"fpfh-radius",
       QT_TRANSLATE_NOOP("ParameterCatalog", "FPFH radius as a multiple of the level's voxel"),
       "x voxel", 1, 50, &P::fpfhRadiusFactor},
      {"clearance",
       QT_TRANSLATE_NOOP("ParameterCatalog", "Probes closer than this to a surface are dropped"),
       "m", 0, 5, &P::probeClearanceM},
      {"standing-height",
       QT_TRANSLATE_NOOP("ParameterCatalog",
                         "Probes higher above the floor join the room below them"),
       "m", 0.1, 100, &P::standingHeightM},
      {"visibility-radius",
       QT_TRANSLATE_NOOP("ParameterCatalog", "Longest probe-to-probe sight line tested"), "m", 0.5,
       200, &P::visibilityRadiusM},
      {"sight-lines", QT_TRANSLATE_NOOP("ParameterCatalog", "Sight lines sampled per probe"),
       "lines", 1, 10000, nullptr, &P::visibilityPairsPerProbe},
      {"merge-visibility",
       QT_TRANSLATE_NOOP("ParameterCatalog",
                         "Share of sight lines seen between two clusters to merge them"),
       "", 0.01, 1, &P::mergeVisibility},
      {"cluster-resolution",
       QT_TRANSLATE_NOOP("ParameterCatalog",
                         "Modularity resolution of the room clustering (higher: smaller rooms)"),
       "", 0.05, 50, &P::clusterResolution},
      {"min-workspace-probes",
       QT_TRANSLATE_NOOP("ParameterCatalog", "Smaller clusters join a neighbour or are dropped"),
       "probes", 1, 100000, nullptr, &P::minWorkspaceProbes},
      {"max-range", QT_TRANSLATE_NOOP("ParameterCatalog", "Longest shell ray kept (0 = no limit)"),
       "m", 0, 1000, &P::maxRangeM},
      {"seed",
       QT_TRANSLATE_NOOP("ParameterCatalog", "Random seed for ray directions and sight lines"), "",
       0, 1e15, nullptr, nullptr, &P::seed},
  };
  return specs;
}

double parameterValue(const PackParameters& parameters, const ParameterSpec& spec) {
  if (spec.real != nullptr) return parameters.*spec.real;
  if (spec.integer != nullptr) return parameters.*spec.integer;
  return double(parameters.*spec.count);
}

void setParameterValue(PackParameters& parameters, const ParameterSpec& spec, double value) {
  if (!(value >= spec.minimum && value <= spec.maximum)) {
    throw Error(ErrorCode::InvalidArgument, {},
                std::string("--") + spec.option + " must be between " + shortNumber(spec.minimum) +
                    " and " + shortNumber(spec.maximum));
  }
  if (spec.real != nullptr) {
    parameters.*spec.real = value;
  } else {
    if (value != std::floor(value))
      throw Error(ErrorCode::InvalidArgument, {},
                  std::string("--") + spec.option + " must be a whole number");
    if (spec.integer != nullptr)
      parameters.*spec.integer = int(value);
    else
      parameters.*spec.count = std::uint64_t(value);
  }
}

}  // namespace plumb
