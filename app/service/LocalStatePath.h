#pragma once
// Where a Device Portal file request may point: inside the app's LocalState, and nowhere else.
//
// WDP names a folder by `path` (backslashes, as on Windows: "\LocalState\packs") and a file by
// `filename`. Both come from the network. A request is confined to <root>/LocalState: `.` and
// `..`, absolute and drive paths, UNC paths, Windows device names (CON, NUL, COM1, ...),
// alternate data streams, characters Windows refuses, and symbolic links anywhere on the way
// are all refused.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace plumb::service {

struct ConfinedPath {
  std::filesystem::path path;  ///< Absolute, inside <root>/LocalState.
  std::string wdpFolder;       ///< The folder as WDP writes it: "\LocalState\packs".
};

/// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or bytes beyond U+10FFFF).
bool validUtf8(std::string_view text);

/// Why a name was refused ("" when it is acceptable as one path component).
std::string componentProblem(const std::string& name);

/// The folder `wdpPath` under `root` (the app's LocalAppData folder). `why` says what was
/// wrong when it returns nothing. The folder need not exist.
std::optional<ConfinedPath> confineFolder(const std::filesystem::path& root,
                                          const std::string& wdpPath, std::string& why);

/// The file `fileName` in the folder `wdpPath`.
std::optional<ConfinedPath> confineFile(const std::filesystem::path& root,
                                        const std::string& wdpPath, const std::string& fileName,
                                        std::string& why);

}  // namespace plumb::service
