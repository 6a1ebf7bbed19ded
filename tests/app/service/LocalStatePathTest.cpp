// Where a Device Portal request may point: inside LocalState only.

#include "service/LocalStatePath.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "TestSupport.h"

namespace {

using plumb::service::confineFile;
using plumb::service::confineFolder;

TEST(LocalStatePath, AcceptsFoldersAndFilesInsideLocalState) {
  const std::filesystem::path root = "/device/app";
  std::string why;
  auto folder = confineFolder(root, "\\LocalState\\packs", why);
  ASSERT_TRUE(folder) << why;
  EXPECT_EQ(folder->path, root / "LocalState" / "packs");
  EXPECT_EQ(folder->wdpFolder, "\\LocalState\\packs");
  // Forward slashes, no leading separator, other letter case: the same folder.
  folder = confineFolder(root, "localstate/packs/", why);
  ASSERT_TRUE(folder) << why;
  EXPECT_EQ(folder->path, root / "LocalState" / "packs");
  auto file =
      confineFile(root, "\\LocalState\\sessions\\2026-12-16-101500", "plumb-session.log", why);
  ASSERT_TRUE(file) << why;
  EXPECT_EQ(file->path,
            root / "LocalState" / "sessions" / "2026-12-16-101500" / "plumb-session.log");
}

TEST(LocalStatePath, RefusesEveryWayOut) {
  const std::filesystem::path root = "/device/app";
  std::string why;
  for (const char* path :
       {"\\LocalState\\..\\..\\etc", "..\\LocalState", "\\LocalState\\.\\packs", "C:\\Windows",
        "\\\\server\\share\\LocalState", "//server/share", "\\RoamingState", "\\", "",
        "\\LocalState\\packs\\CON", "\\LocalState\\nul.txt", "\\LocalState\\COM1",
        "\\LocalState\\a:stream", "\\LocalState\\bad|name", "\\LocalState\\trailing.",
        "\\LocalState\\x\x01y"}) {
    EXPECT_FALSE(confineFolder(root, path, why)) << path;
    EXPECT_FALSE(why.empty()) << path;
  }
  for (const char* name : {"..", ".", "..\\x", "../x", "/etc/passwd", "a\\b", "x:stream", "NUL",
                           "lpt9.log", "", "name ", "question?"}) {
    EXPECT_FALSE(confineFile(root, "\\LocalState\\packs", name, why)) << name;
    EXPECT_FALSE(why.empty()) << name;
  }
}

TEST(LocalStatePath, RefusesPathsThroughLinks) {
  const plumb::test::TempDir dir;
  const std::filesystem::path root = dir.path() / "app";
  std::filesystem::create_directories(root / "LocalState" / "packs");
  std::filesystem::create_directories(dir.path() / "outside");
  std::filesystem::create_directory_symlink(dir.path() / "outside", root / "LocalState" / "link");
  std::filesystem::create_symlink(dir.path() / "outside" / "f",
                                  root / "LocalState" / "packs" / "f");
  std::string why;
  EXPECT_FALSE(confineFolder(root, "\\LocalState\\link", why));
  EXPECT_FALSE(confineFile(root, "\\LocalState\\link", "x", why));
  EXPECT_FALSE(confineFile(root, "\\LocalState\\packs", "f", why));
  EXPECT_TRUE(confineFile(root, "\\LocalState\\packs", "g", why)) << why;
}

}  // namespace
