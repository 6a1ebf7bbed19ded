#include "service/LocalStatePath.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace plumb::service {
namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::toupper(c)); });
  return s;
}

bool isDeviceName(const std::string& name) {
  // Windows reserves these names with any extension ("NUL.txt" is the null device too).
  const std::string stem = upper(name.substr(0, name.find('.')));
  static const std::array<const char*, 6> plain = {"CON", "PRN", "AUX", "NUL", "CONIN$", "CONOUT$"};
  for (const char* p : plain)
    if (stem == p) return true;
  return stem.size() == 4 && (stem.rfind("COM", 0) == 0 || stem.rfind("LPT", 0) == 0) &&
         stem[3] >= '0' && stem[3] <= '9';
}

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::string current;
  for (char c : path) {
    if (c == '\\' || c == '/') {
      if (!current.empty()) parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) parts.push_back(current);
  return parts;
}

// No component on the way from the root may be a link: a link planted in LocalState (by
// anything) must not lead a request outside it.
bool crossesLink(const std::filesystem::path& root, const std::vector<std::string>& parts) {
  std::filesystem::path at = root;
  for (const std::string& part : parts) {
    at /= part;
    std::error_code ec;
    const auto status = std::filesystem::symlink_status(at, ec);
    if (ec || status.type() == std::filesystem::file_type::not_found) return false;
    if (status.type() == std::filesystem::file_type::symlink) return true;
  }
  return false;
}

}  // namespace

std::string componentProblem(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name == "." || name == "..") return "'" + name + "' (a relative step)";
  if (name.size() > 255) return "a name longer than 255 characters";
  for (unsigned char c : name) {
    if (c < 0x20) return "a control character in '" + name + "'";
    if (std::string_view("<>:\"/\\|?*").find(char(c)) != std::string_view::npos)
      return "the character '" + std::string(1, char(c)) + "' in '" + name + "'";
  }
  if (name.back() == '.' || name.back() == ' ') return "a trailing dot or space in '" + name + "'";
  if (isDeviceName(name)) return "the device name '" + name + "'";
  return {};
}

std::optional<ConfinedPath> confineFolder(const std::filesystem::path& root,
                                          const std::string& wdpPath, std::string& why) {
  if (wdpPath.rfind("\\\\", 0) == 0 || wdpPath.rfind("//", 0) == 0) {
    why = "a network (UNC) path";
    return std::nullopt;
  }
  std::vector<std::string> parts = splitPath(wdpPath);
  if (parts.empty() || upper(parts[0]) != "LOCALSTATE") {
    why = "a path outside \\LocalState";
    return std::nullopt;
  }
  parts[0] = "LocalState";
  for (const std::string& part : parts) {
    why = componentProblem(part);
    if (!why.empty()) return std::nullopt;
  }
  if (crossesLink(root, parts)) {
    why = "a path through a link";
    return std::nullopt;
  }
  ConfinedPath out;
  out.path = root;
  for (const std::string& part : parts) {
    out.path /= part;
    out.wdpFolder += "\\" + part;
  }
  return out;
}

std::optional<ConfinedPath> confineFile(const std::filesystem::path& root,
                                        const std::string& wdpPath, const std::string& fileName,
                                        std::string& why) {
  why = componentProblem(fileName);
  if (!why.empty()) return std::nullopt;
  std::optional<ConfinedPath> folder = confineFolder(root, wdpPath, why);
  if (!folder) return std::nullopt;
  if (crossesLink(folder->path, {fileName})) {
    why = "a link";
    return std::nullopt;
  }
  folder->path /= fileName;
  return folder;
}

}  // namespace plumb::service
