#pragma once
// The "as-built" scene the simulated sensor sees: the BIM model changed by a deviation spec.
//
// Deviation spec (JSON, every field optional):
//   {"clutter": [{"kind": "person" | "pallet" | "machine" | "box", "count": 2,
//                 "sizeM": [w, d, h]}],            // size only for "box"
//    "remove": ["<GlobalId>", ...],                  // elements missing on site
//    "move":   [{"globalId": "<GlobalId>", "offsetM": [dx, dy, dz]}],  // elements built elsewhere
//    "seed": 7}                                      // clutter placement
// Clutter stands on the floor at random positions of the scanned workspace, clear of the
// standing point. Everything is in the BIM frame (metres, relative to the model origin).

#include <cstdint>
#include <string>
#include <vector>

#include "desktop/model/Model.h"

namespace plumb {

struct ClutterRequest {
  std::string kind;  ///< person, pallet, machine or box.
  int count = 1;
  Vec3f sizeM = Vec3f::Zero();  ///< Only for "box".
};

struct ElementMove {
  std::string globalId;
  Vec3f offsetM = Vec3f::Zero();
};

struct DeviationSpec {
  std::vector<ClutterRequest> clutter;
  std::vector<std::string> remove;
  std::vector<ElementMove> move;
  std::uint64_t seed = 1;
};

/// Parses a deviation spec file; throws Error naming the file on bad JSON or fields.
DeviationSpec readDeviationSpec(const std::string& path);

struct PlacedClutter {
  std::string kind;
  Vec3f centreM = Vec3f::Zero();  ///< Of the footprint, on the floor (relative to origin).
  Vec3f sizeM = Vec3f::Zero();
  float yawRad = 0;
};

struct AsBuiltScene {
  /// What was changed, for the ground truth.
  struct Summary {
    std::vector<PlacedClutter> clutter;
    std::vector<std::string> removed;  ///< GlobalIds actually found and removed.
    std::vector<ElementMove> moved;    ///< Moves actually applied.
  };
  TriangleMesh mesh;
  std::vector<std::int32_t> triangleElement;  ///< Model element, or -1 for clutter.
  Summary summary;
};

/// `floorProbes` are candidate clutter positions (navigable probes of the scanned room, relative
/// to the model origin); `standing` is kept clear by 1 m. Unknown GlobalIds throw
/// Error(InvalidArgument).
AsBuiltScene buildAsBuiltScene(const Model& model, const DeviationSpec& spec,
                               const std::vector<Vec3f>& floorProbes, const Vec3f& standing);

/// How far a walk keeps clutter from its path: the largest piece's half diagonal (a machine,
/// 1.17 m) and a shoulder's width.
constexpr float kClutterClearOfWalkM = 1.6f;

/// The same with every point of `keepClear` (a walk's path) kept clear by `clearM`.
AsBuiltScene buildAsBuiltScene(const Model& model, const DeviationSpec& spec,
                               const std::vector<Vec3f>& floorProbes,
                               const std::vector<Vec3f>& keepClear, float clearM);

}  // namespace plumb
