#include "service/HeadsetStatus.h"

#include <fstream>

#include "headset/common/UtcTime.h"
#include "headset/pack/PackReader.h"
#include "headset/session/SessionLog.h"
#include "headset/session/SessionManifest.h"
#include "service/HeadsetApp.h"

namespace plumb::service {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool isStringOrAbsent(const json& object, const char* key) {
  return !object.contains(key) || object[key].is_string() || object[key].is_number();
}

// The verified pack active/ holds: named by its SHA-256, and readable whole. Null when none.
json activePackOnDisk(const fs::path& localState) {
  std::error_code ec;
  for (fs::directory_iterator it(localState / "active", ec), end; !ec && it != end;
       it.increment(ec)) {
    const fs::path file = it->path();
    if (!it->is_regular_file(ec) || it->is_symlink(ec) || file.extension() != ".plumbpack")
      continue;
    try {
      const std::string sha256 = sha256OfFile(file.string());
      if (file.filename() != sha256.substr(0, 16) + ".plumbpack") continue;
      return activePackRecord(file.filename().string(), sha256, readPackFile(file.string()));
    } catch (const std::exception&) {
      continue;  // not a pack the app made
    }
  }
  return nullptr;
}

// The newest session recorded (folder names are their start times).
json lastSessionOnDisk(const fs::path& localState) {
  std::string newest;
  std::error_code ec;
  for (fs::directory_iterator it(localState / "sessions", ec), end; !ec && it != end;
       it.increment(ec))
    if (it->is_directory(ec) && !it->is_symlink(ec))
      newest = std::max(newest, it->path().filename().string());
  if (newest.empty()) return nullptr;
  return {{"name", newest}, {"recorded", true}};
}

json rebuilt(const fs::path& localState, json status, const std::string& why) {
  const fs::path file = localState / kStatusFileName;
  std::string aside =
      std::string(kStatusFileName) + ".damaged-" + utcNowFormatted("%Y%m%dT%H%M%SZ");
  std::error_code ec;
  for (int n = 2; fs::exists(fs::symlink_status(localState / aside, ec)); ++n)
    aside = std::string(kStatusFileName) + ".damaged-" + utcNowFormatted("%Y%m%dT%H%M%SZ") + "-" +
            std::to_string(n);
  fs::rename(file, localState / aside, ec);  // renames a link itself, never what it names
  status["activePack"] = activePackOnDisk(localState);
  status["lastSession"] = lastSessionOnDisk(localState);
  status["rebuilt"] = json{{"at", utcNow()},
                           {"reason", "status.json was damaged (" + why + ")"},
                           {"setAsideAs", ec ? std::string() : aside}};
  return status;
}

}  // namespace

json activePackRecord(const std::string& file, const std::string& sha256, const Pack& pack) {
  return {{"file", file},
          {"sha256", sha256},
          {"contentSha256", pack.contentSha256},
          {"source", pack.sourceName},
          {"workspaces", pack.workspaces.size()},
          {"activatedAt", nullptr}};
}

std::string statusShapeProblem(const json& status) {
  if (!status.is_object()) return "not a JSON object";
  const json active = status.value("activePack", json());
  if (!active.is_null() && (!active.is_object() || !active.contains("file") ||
                            !active["file"].is_string() || !isStringOrAbsent(active, "sha256")))
    return "activePack is not a pack record";
  if (active.is_object()) {
    const std::string name = active["file"].get<std::string>();
    if (name.find_first_of("/\\") != std::string::npos || name == ".." || name.empty())
      return "activePack names a file outside active/";
  }
  const json last = status.value("lastSession", json());
  if (!last.is_null() && !last.is_object()) return "lastSession is not a session record";
  const json packs = status.value("packs", json::array());
  if (!packs.is_array()) return "packs is not a list";
  for (const json& p : packs)
    if (!p.is_object()) return "packs holds something other than pack verdicts";
  return {};
}

json loadHeadsetStatus(const fs::path& localState, json fresh) {
  const fs::path file = localState / kStatusFileName;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) return fresh;
  json previous;
  std::string why;
  try {
    if (fs::is_symlink(fs::symlink_status(file, ec))) throw std::runtime_error("a link");
    std::ifstream in(file);
    previous = json::parse(in);
    why = statusShapeProblem(previous);
  } catch (const std::exception& e) {
    why = std::string("unreadable: ") + e.what();
  }
  if (!why.empty()) return rebuilt(localState, std::move(fresh), why);
  const json active = previous.value("activePack", json());
  try {
    if (active.is_object() &&
        sha256OfFile((localState / "active" / active.value("file", "")).string()) ==
            active.value("sha256", ""))
      fresh["activePack"] = active;
  } catch (const std::exception&) {
    // The pack named is gone: none is active.
  }
  fresh["lastSession"] = previous.value("lastSession", json());
  fresh["packs"] = previous.value("packs", json::array());
  return fresh;
}

}  // namespace plumb::service
