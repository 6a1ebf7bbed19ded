#pragma once
// Ground truth of a synthetic building as JSON, for benchmarks and tests:
//
// {"generator": {"kind": "apartment", "rooms": 94, "seed": 1, "hiddenElements": true},
//  "rooms": [{"id": "R001", "name": "A001 Corridor", "footprint": [[x, y], ...],
//             "floor": z0, "ceiling": z1}, ...],
//  "elements": [{"globalId", "type", "name", "storey", "min": [x, y, z], "max": [x, y, z]}, ...]}
//
// BIM frame, metres. Footprints are the CCW interiors of SynthBuilding::rooms; element bounds
// are those of the element's triangles (origin added), rounded to 0.1 mm. Elements without
// triangles are left out.

#include <string>

#include "desktop/synth/BuildingSynth.h"

namespace plumb {

/// Writes atomically ("<path>.tmp" then rename); throws Error(WriteFailed, path, reason).
void writeTruthJson(const SynthBuilding& building, const std::string& path);

}  // namespace plumb
