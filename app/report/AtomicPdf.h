#pragma once
// A PDF written the way every Plumb file is: into a temporary file beside the target, then
// renamed over it, so a failed or cancelled write never leaves half a report.

#include <QPdfWriter>
#include <functional>
#include <string>

namespace plumb {

/// Calls `draw` with a writer on a temporary file, then renames it to `path`. `draw` may
/// throw; the temporary file is then removed. Throws Error(WriteFailed) naming `path`.
void writePdfAtomically(const std::string& path, const std::function<void(QPdfWriter&)>& draw);

}  // namespace plumb
