#pragma once
// plumb-headset as a child process of a test, on free loopback ports (HTTPS and plain HTTP),
// with user "coordinator" and password "s3cret". It can be told to stop and be started again on
// the same root, and says whether it died on its own (an abort, say).

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace plumb::test {

class HeadsetProcess {
 public:
  HeadsetProcess(const std::filesystem::path& root, const std::vector<std::string>& extra = {})
      : root_(root) {
    std::filesystem::create_directories(root);
    std::ofstream(root.string() + ".password") << "s3cret\n";
    const std::string log = root.string() + ".log";
    std::fflush(nullptr);  // else the child writes this process's unflushed output again
    pid_ = fork();
    if (pid_ == 0) {
      std::freopen(log.c_str(), "w", stdout);
      std::vector<std::string> args = {PLUMB_HEADSET,
                                       "--root",
                                       root.string(),
                                       "--user",
                                       "coordinator",
                                       "--password-file",
                                       root.string() + ".password",
                                       "--http-port",
                                       "0"};
      args.insert(args.end(), extra.begin(), extra.end());
      std::vector<char*> argv;
      argv.reserve(args.size() + 1);
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(PLUMB_HEADSET, argv.data());
      _exit(127);
    }
    for (int i = 0; i < 200 && httpPort == 0 && alive(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::ifstream in(log);
      std::string line;
      while (std::getline(in, line)) {
        if (line.find("SHA-256 ") != std::string::npos)
          fingerprint = line.substr(line.find("SHA-256 ") + 8);
        if (line.rfind("listening on https://127.0.0.1:", 0) == 0)
          port = std::stoi(line.substr(line.rfind(':') + 1));
        if (line.rfind("listening on http://127.0.0.1:", 0) == 0)
          httpPort = std::stoi(line.substr(line.rfind(':') + 1));
      }
    }
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(root / "LocalAppData", ec))
      localState = entry.path() / "LocalState";
  }
  ~HeadsetProcess() {
    if (alive()) kill(pid_, SIGTERM);
    if (exitStatus_ < 0) waitpid(pid_, &exitStatus_, 0);
  }
  HeadsetProcess(const HeadsetProcess&) = delete;
  HeadsetProcess& operator=(const HeadsetProcess&) = delete;

  /// Whether it still runs (false once it ended, however).
  bool alive() {
    if (exitStatus_ >= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) exitStatus_ = status;
    return exitStatus_ < 0;
  }
  /// How it ended ("running" while it runs): "signal 6" for an abort, "exit 1", ...
  std::string ending() {
    if (alive()) return "running";
    if (WIFSIGNALED(exitStatus_)) return "signal " + std::to_string(WTERMSIG(exitStatus_));
    return "exit " + std::to_string(WEXITSTATUS(exitStatus_));
  }
  std::string url() const { return "https://127.0.0.1:" + std::to_string(port); }

  pid_t pid() const { return pid_; }

  int port = 0, httpPort = 0;
  std::string fingerprint;
  std::filesystem::path localState;

 private:
  std::filesystem::path root_;
  pid_t pid_ = -1;
  int exitStatus_ = -1;
};

}  // namespace plumb::test
