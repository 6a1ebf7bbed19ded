#include "headset/registration/RegistrationOptions.h"

namespace plumb {

ScoreDistances scoreDistances(const RegistrationOptions& options, float baseM) {
  ScoreDistances d;
  d.fit = options.inlierFactor * baseM;
  d.tight = options.icpRadiusFactors.empty() ? d.fit : options.icpRadiusFactors.back() * baseM;
  return d;
}

}  // namespace plumb
