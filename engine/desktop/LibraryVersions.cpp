#include "desktop/LibraryVersions.h"

#include <assimp/version.h>
#include <embree3/rtcore_config.h>
#include <tbb/version.h>

#include <Eigen/Core>

namespace plumb {

std::vector<std::pair<std::string, std::string>> desktopLibraryVersions() {
  const auto dotted = [](unsigned a, unsigned b, unsigned c) {
    return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
  };
  return {{"Eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
          {"oneTBB", std::to_string(TBB_VERSION_MAJOR) + "." + std::to_string(TBB_VERSION_MINOR)},
          {"Embree", RTC_VERSION_STRING},
          {"assimp", dotted(aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch())}};
}

}  // namespace plumb
