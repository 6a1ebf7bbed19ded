#pragma once
// LocalState\status.json as the headset app reads it at start: the state the last run left, or,
// when the file is damaged (unreadable, or not the shape the app writes, as a forged upload may
// be), set aside as status.json.damaged-<UTC time> and the state rebuilt from what is on disk.
// Either way the app starts: a damaged file never stops it, at this start or any later one.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace plumb {
struct Pack;
}

namespace plumb::service {

/// status.json's record of the pack active as `file` in active/ (its SHA-256 `sha256`); its
/// activation time is for the caller to set.
nlohmann::json activePackRecord(const std::string& file, const std::string& sha256,
                                const Pack& pack);

/// Why `status` is not the shape the app writes; empty when it is.
std::string statusShapeProblem(const nlohmann::json& status);

/// `fresh` (the status of an app with nothing yet) with what `localState` holds: the active
/// pack (when it is still there and its SHA-256 matches), the last session and the pack
/// history. A damaged status.json is set aside and the active pack found again in active/ (a
/// pack whose name is its SHA-256's first 16 digits and that reads whole); `rebuilt` then says
/// why and where the damaged file went.
nlohmann::json loadHeadsetStatus(const std::filesystem::path& localState, nlohmann::json fresh);

}  // namespace plumb::service
