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

/// The UTF-16 code units of valid UTF-8 `text` (what Windows counts a name's length in).
std::size_t utf16Units(std::string_view text) {
  std::size_t units = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) units += c >= 0xF0 ? 2 : 1;  // lead bytes; 4-byte ones are pairs
  return units;
}

}  // namespace

bool validUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t length = c < 0x80         ? 1
                               : (c >> 5) == 6  ? 2
                               : (c >> 4) == 14 ? 3
                               : (c >> 3) == 30 ? 4
                                                : 0;
    if (length == 0 || i + length > text.size()) return false;
    std::uint32_t code = length == 1 ? c : c & (0x7F >> length);
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return false;
      code = (code << 6) | (next & 0x3F);
    }
    static const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
      return false;  // overlong, beyond Unicode, or a UTF-16 surrogate
    i += length;
  }
  return true;
}

std::string componentProblem(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name == "." || name == "..") return "'" + name + "' (a relative step)";
  if (!validUtf8(name)) return "a name that is not valid UTF-8";
  if (utf16Units(name) > 255) return "a name longer than 255 characters";
  if (name.size() > 255)
    return "a name of " + std::to_string(name.size()) +
           " bytes in UTF-8 (this emulator's storage holds names up to 255 bytes)";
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
