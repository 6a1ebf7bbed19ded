#pragma once
// What the BCF tests share: running plumb, reading its JSON, and a site whose two walls seen
// best are changed (one built 5 cm off, one taken out).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "TestSupport.h"

namespace plumb::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a command, its output into `out`; its exit status.
inline int run(const std::string& command, const std::string& out) {
  const int raw = std::system((command + " >'" + out + "' 2>'" + out + ".err'").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

inline QJsonObject jsonOf(const std::string& text) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

// `plumb ARGS`, which must succeed; its standard output.
inline std::string plumbOk(const std::string& args, const TempDir& dir) {
  const std::string out = dir.file("plumb.out");
  const int status = run(std::string(PLUMB_CLI) + " " + args, out);
  EXPECT_EQ(status, 0) << "plumb " << args << "\n" << slurp(out + ".err");
  return slurp(out);
}

// A site of the BCF tests: its model, and its pack prepared in the test's folder.
struct TestSite {
  std::string model, pack;
  const TempDir* dir = nullptr;

  /// Simulates room `room` (seed `seed`, with the deviation spec at `changes` if any) into the
  /// folder NAME; returns the `plumb review` command of that session at its true pose
  /// (--pose-file NAME/truth.json), for the caller to add its options to.
  std::string capture(const std::string& name, int room, int seed,
                      const std::string& changes = {}) const {
    const std::string common = "--model '" + model + "' --pack " + pack;
    plumbOk("simulate " + common + " --room " + std::to_string(room) + " --seed " +
                std::to_string(seed) + (changes.empty() ? "" : " --deviations " + changes) +
                " -o " + dir->file(name) + " -q",
            *dir);
    return "review " + common + " --session " + dir->file(name) + " --pose-file " +
           dir->file(name + "/truth.json");
  }
};

/// Prepares `model`'s pack in `dir`.
inline TestSite preparedSite(const std::string& model, const TempDir& dir) {
  TestSite site{model, dir.file("site.plumbpack"), &dir};
  plumbOk("prepare '" + model + "' -o " + site.pack + " -q", dir);
  return site;
}

// What a site changes: a wall built 5 cm off, and an element taken out.
struct WallsChanged {
  std::string moved, removed;
};

/// The element of one of `types` (prefixes of the IFC type) seen best: the largest observed
/// area, within tolerance (or also uncertain, unless `withinOnly`), other than `except`.
inline std::string seenBest(const QJsonObject& review, const std::vector<QString>& types,
                            bool withinOnly, const std::string& except = {}) {
  std::pair<double, std::string> best{-1.0, {}};
  for (const QJsonValue v : review.value("elements").toArray()) {
    const QJsonObject e = v.toObject();
    const QString status = e.value("status").toString();
    const std::string id = e.value("globalId").toString().toStdString();
    const bool typed = std::any_of(types.begin(), types.end(), [&](const QString& t) {
      return e.value("type").toString().startsWith(t);
    });
    if (typed && id != except && (status == "within" || (status == "uncertain" && !withinOnly)))
      best = std::max(best, {e.value("observedAreaM2").toDouble(), id});
  }
  return best.second;
}

inline WallsChanged wallsSeenBest(const QJsonObject& review, bool withinOnly = false) {
  const std::string moved = seenBest(review, {"IfcWall"}, withinOnly);
  const std::string removed = seenBest(review, {"IfcWall"}, withinOnly, moved);
  if (moved.empty() || removed.empty()) return {};
  return {moved, removed};
}

/// A deviation spec at `path`: `walls.removed` taken out and, unless the wall was fixed,
/// `walls.moved` built 5 cm off (diagonally in plan).
inline void writeChanges(const std::string& path, const WallsChanged& walls,
                         bool wallFixed = false) {
  std::ofstream spec(path);
  spec << R"({"remove": [")" << walls.removed << R"("])";
  if (!wallFixed)
    spec << R"(, "move": [{"globalId": ")" << walls.moved << R"(", "offsetM": [0.05, 0.05, 0]}])";
  spec << "}";
}

inline std::string statusOf(const QJsonObject& review, const std::string& globalId) {
  for (const QJsonValue v : review.value("elements").toArray())
    if (v.toObject().value("globalId").toString().toStdString() == globalId)
      return v.toObject().value("status").toString().toStdString();
  return "not in view";
}

// The web BCF readers (bcf-readers/, installed by tools/setup.sh) and their scripts.
inline const std::string kReaders = std::string(PLUMB_SOURCE_DIR) + "/tests/app/report/bcf-readers";

// What a reader saw of `archive`, as its script prints it.
inline QJsonObject readWith(const std::string& script, const std::string& archive,
                            const std::string& version, const TempDir& dir) {
  const std::string out = dir.file("reader.json");
  const int status =
      run("node '" + kReaders + "/" + script + "' '" + archive + "' " + version, out);
  EXPECT_EQ(status, 0) << script << ": " << slurp(out + ".err");
  return jsonOf(slurp(out));
}

inline const char* const kScripts[] = {"read-with-thatopen.mjs", "read-with-bcfjs.mjs"};

// Why the web readers cannot run here; empty when they can.
inline std::string readersMissing() {
  if (std::system("command -v node > /dev/null 2>&1") != 0)
    return "node is not installed (tools/setup.sh installs it)";
  if (!std::filesystem::exists(kReaders + "/node_modules/@thatopen/components") ||
      !std::filesystem::exists(kReaders + "/node_modules/@parametricos/bcf-js"))
    return "the BCF readers are not installed in " + kReaders + " (tools/setup.sh installs them)";
  return {};
}

}  // namespace plumb::test
