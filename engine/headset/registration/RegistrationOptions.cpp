#include "headset/registration/RegistrationOptions.h"

#include <algorithm>

namespace plumb {

// Out of line: GCC 12 warns of the vector as maybe uninitialised when an inline default
// constructor of this struct is inlined into copies of RegistrationOptions temporaries.
RegistrationPrior::RegistrationPrior() = default;

bool RegistrationPrior::allows(int workspace) const {
  return workspaces.empty() ||
         std::find(workspaces.begin(), workspaces.end(), workspace) != workspaces.end();
}

ScoreDistances scoreDistances(const RegistrationOptions& options, float baseM) {
  ScoreDistances d;
  d.fit = options.inlierFactor * baseM;
  d.tight = options.icpRadiusFactors.empty() ? d.fit : options.icpRadiusFactors.back() * baseM;
  d.onSurface = {std::min(baseM, d.fit), d.tight};
  return d;
}

}  // namespace plumb
