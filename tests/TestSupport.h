#pragma once
// Helpers shared by the tests: the shared data folder (skip when absent) and temp folders.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

namespace plumb::test {

/// Path of a file in ../shared/data, or "" when the folder is absent.
inline std::string sharedData(const std::string& relative) {
  const std::filesystem::path root(PLUMB_SHARED_DATA);
  if (!std::filesystem::exists(root)) return {};
  return (root / relative).string();
}

/// The whole content of a file ("" when it cannot be opened).
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Waits until `condition` holds, looking every 20 ms, for at most `limit`; true when it held.
/// A wait on an event, not a fixed delay: it returns as soon as the event happened.
inline bool eventually(const std::function<bool()>& condition,
                       std::chrono::milliseconds limit = std::chrono::seconds(20)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

/// A fresh folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "plumb-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace plumb::test

/// Skips the current test with a message when a shared-data file is missing.
#define PLUMB_REQUIRE_SHARED(var, relative)                    \
  const std::string var = ::plumb::test::sharedData(relative); \
  if (var.empty() || !std::filesystem::exists(var))            \
  GTEST_SKIP() << "shared test data not found (" << relative << "); skipping"
