#pragma once
// Writing .plumbpack files (layout in headset/pack/PackFormat.h), atomically.

#include <string>

#include "headset/pack/Pack.h"

namespace plumb {

/// Serialises `pack` (its formatVersion, contentSha256 and manifestJson are ignored and
/// recomputed). Returns the hex SHA-256 of the content.
std::string serializePack(const Pack& pack, std::string& bytes);

/// Writes `pack` to `path` through a temporary file and a rename. Returns the content hash.
std::string writePackFile(const Pack& pack, const std::string& path);

}  // namespace plumb
