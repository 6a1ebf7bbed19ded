// The headset engine must build for a headset: no desktop library may be included there, and
// no desktop or app header either. (CMake also refuses to configure when a headset target links
// a desktop library, and the headset's include root exposes only headset/.)

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

/// "file:line: text" of every line of the headset engine's sources that matches `pattern`;
/// `files` counts the sources read.
std::vector<std::string> linesMatching(const std::regex& pattern, int& files) {
  const std::filesystem::path root = std::filesystem::path(PLUMB_SOURCE_DIR) / "engine" / "headset";
  std::vector<std::string> out;
  files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp" && ext != ".hpp") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    for (int number = 1; std::getline(in, line); ++number)
      if (std::regex_search(line, pattern))
        out.push_back(entry.path().string() + ":" + std::to_string(number) + ": " + line);
  }
  return out;
}

TEST(HeadsetEngine, IncludesNoDesktopLibrary) {
  const std::regex forbidden(
      R"re(#\s*include\s*[<"](Q[A-Z]\w*|qt\w*/|vtk\w*|assimp/|embree\d?/|opencv2?/|pcl/|httplib|openssl/))re");
  int files = 0;
  for (const std::string& line : linesMatching(forbidden, files))
    ADD_FAILURE() << "includes a desktop library: " << line;
  EXPECT_GT(files, 5);
}

TEST(HeadsetEngine, IncludesNoDesktopOrAppHeader) {
  const std::regex outside(
      R"re(#\s*include\s*[<"](desktop|core|cli|studio|report|device|service|app|engine)/|#\s*include\s*"\.\./)re");
  int files = 0;
  for (const std::string& line : linesMatching(outside, files))
    ADD_FAILURE() << "includes code outside the headset engine: " << line;
  EXPECT_GT(files, 5);
}

}  // namespace
