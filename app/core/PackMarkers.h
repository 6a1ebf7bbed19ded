#pragma once
// The QR markers of a pack as the CLI and Plumb Studio edit them: add (at a point on an
// element, or automatically), remove, list, and the pack rewritten with them.

#include <QJsonArray>
#include <QString>
#include <vector>

#include "desktop/markers/MarkerPlacement.h"
#include "headset/pack/Pack.h"

namespace plumb {

/// The pack at `path` rewritten atomically with `markers` in place of its own (read and
/// verified first). Returns the new content SHA-256.
std::string rewritePackMarkers(const QString& path, const std::vector<PackMarker>& markers);

/// Per marker: id, element (GlobalId, type, name, storey), room, size, centre and facing
/// (BIM frame), T_bim_from_marker (row-major), and a note when the size is outside the
/// recommended 10 to 25 cm.
QJsonArray markersJson(const Pack& pack);

/// The note for a size outside the 10 to 25 cm that detect reliably; empty inside it.
std::string markerSizeAdvice(double sizeM);

}  // namespace plumb
