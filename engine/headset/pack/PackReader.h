#pragma once
// Reading .plumbpack files (see PackFormat.h). Part of the headset engine.
//
// Every structural fact is checked before it is used: magic, version, sizes, the content hash,
// the manifest, and every array's bounds and counts. A bad file raises plumb::Error with
// Truncated, Corrupt, UnsupportedVersion or FileUnreadable and the file's name; it never crashes.

#include <cstddef>
#include <cstdint>
#include <string>

#include "headset/pack/Pack.h"

namespace plumb {

/// Reads and verifies the pack at `path`.
Pack readPackFile(const std::string& path);

/// Reads and verifies a pack held in memory; `label` names it in errors. `verifyHash` false
/// skips only the content hash (for fuzzing the structural checks behind it).
Pack readPackBytes(const std::uint8_t* data, std::size_t size, const std::string& label,
                   bool verifyHash = true);

}  // namespace plumb
