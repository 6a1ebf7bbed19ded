#pragma once
// The printable sheet of a pack's QR markers (PDF): one page per marker, the code drawn as
// vectors at its true printed size, with its id, the element, storey and room it goes on, its
// coordinates and how to place it, and a scale bar to check the print.

#include <string>

#include "headset/pack/Pack.h"

namespace plumb {

/// Written atomically. Throws Error(InvalidArgument) when the pack has no markers,
/// Error(WriteFailed) naming `path` when it cannot be written.
void writeMarkerSheet(const std::string& path, const Pack& pack);

}  // namespace plumb
