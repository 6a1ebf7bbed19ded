#pragma once
// What the command line's tests share: running `plumb` as users and scripts do, and a generated
// 4-room lab with its pack, made once per test program.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <QJsonDocument>
#include <QJsonObject>
#include <fstream>
#include <sstream>
#include <string>

#include "TestSupport.h"

namespace plumb::test {

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline Result runPlumb(const std::string& args, const plumb::test::TempDir& dir) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string command = std::string(PLUMB_CLI) + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

inline QJsonObject json(const std::string& text) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

class Cli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    siteDir = new plumb::test::TempDir;
    const Result synth =
        runPlumb("synth lab --rooms 4 --seed 3 -o " + siteDir->file("site"), *siteDir);
    ASSERT_EQ(synth.status, 0) << synth.err;
    const Result prep = runPlumb("prepare " + siteDir->file("site/model.glb") + " -o " +
                                     siteDir->file("site.plumbpack") +
                                     " --json -q --export-probes " + siteDir->file("probes.csv"),
                                 *siteDir);
    ASSERT_EQ(prep.status, 0) << prep.err;
    prepareSummary = new QJsonObject(json(prep.out));
  }
  static void TearDownTestSuite() {
    delete prepareSummary;
    delete siteDir;
  }
  static inline plumb::test::TempDir* siteDir = nullptr;
  static inline QJsonObject* prepareSummary = nullptr;
};

}  // namespace plumb::test
