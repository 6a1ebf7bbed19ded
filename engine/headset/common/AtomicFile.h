#pragma once
// Writing a file so that readers see either the old file or the complete new one, never a
// half-written one: the bytes go to a temporary file in the same folder, are flushed to disk,
// and the temporary is renamed over the target.

#include <string>
#include <string_view>

namespace plumb {

/// Throws Error(WriteFailed, path, reason); on failure the target is left untouched and the
/// temporary removed.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace plumb
