#include "desktop/prep/SitePreparation.h"

#include <chrono>

#include "desktop/prep/SitePreparer.h"

namespace plumb {

SitePreparation prepareSite(const Model& model, const PackParameters& parameters,
                            const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  SitePreparer preparer(model);
  const double sceneSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  SitePreparation out = preparer.prepare(parameters, progress);
  out.stages.front().seconds = sceneSeconds;
  return out;
}

}  // namespace plumb
