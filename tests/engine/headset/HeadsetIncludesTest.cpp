// The headset engine must build for a headset: no desktop library may be included there.
// (CMake also refuses to configure when a headset target links one.)

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace {

TEST(HeadsetEngine, IncludesNoDesktopLibrary) {
  const std::filesystem::path root = std::filesystem::path(PLUMB_SOURCE_DIR) / "engine" / "headset";
  ASSERT_TRUE(std::filesystem::exists(root));
  const std::regex forbidden(
      R"re(#\s*include\s*[<"](Q[A-Z]\w*|qt\w*/|vtk\w*|assimp/|embree\d?/|opencv2?/|pcl/|httplib|openssl/))re");
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp" && ext != ".hpp") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      EXPECT_FALSE(std::regex_search(line, forbidden))
          << entry.path() << ":" << number << " includes a desktop library: " << line;
    }
  }
  EXPECT_GT(files, 5);
}

}  // namespace
