#pragma once
// The versions of the libraries the desktop engine is built with (for About boxes and
// `--version`), so that no caller needs their headers.

#include <string>
#include <utility>
#include <vector>

namespace plumb {

/// ("Eigen", "3.4.0"), ("oneTBB", "2021.8"), ("Embree", "3.13.5"), ("assimp", "5.2.5").
std::vector<std::pair<std::string, std::string>> desktopLibraryVersions();

}  // namespace plumb
