#pragma once
// A small pack of three workspaces, every level filled and one marker, for the tests of the
// pack's writer, reader and the headset service that activates packs.

#include <random>
#include <string>

#include "desktop/pack/PackWriter.h"
#include "headset/markers/Marker.h"
#include "headset/pack/PackFormat.h"

namespace plumb {

inline Pack samplePack() {
  Pack pack;
  pack.createdBy = "plumb test";
  pack.createdAt = "2026-12-12T00:00:00Z";
  pack.sourceName = "model.ifc";
  pack.sourceSha256 = std::string(64, 'a');
  pack.origin = Vec3d(512345.25, 5401234.5, 312.0);
  pack.elements = {{"2O2Fr$t4X7Zf8NOew3FLOH", "IfcWall", "Wall 1", "Level 1"},
                   {"1kTvXnbbzCWw8lcMd1dR4o", "IfcSlab", "Floor", "Level 1"}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-5, 5);
  for (int w = 0; w < 3; ++w) {
    PackWorkspace ws;
    ws.name = "A10" + std::to_string(w) + " Room";
    ws.spaces.push_back({"3vB2YO$MX4xv5uCqZZG05x", "A10" + std::to_string(w), "Room", 17});
    ws.boundsMin = Vec3f(-5, -5, -5);
    ws.boundsMax = Vec3f(5, 5, 5);
    for (int p = 0; p < 7 + w; ++p) ws.probes.emplace_back(u(rng), u(rng), u(rng));
    for (int l = 0; l < kPackLevelCount; ++l) {
      PackLevel& level = ws.levels[std::size_t(l)];
      level.voxelM = 0.075f * float(1 << l);
      const int n = 50 * (w + 1) / (l + 1);
      for (int i = 0; i < n; ++i) {
        level.points.emplace_back(u(rng), u(rng), u(rng));
        level.normals.push_back(Vec3f(u(rng), u(rng), u(rng)).normalized());
        level.elements.push_back(std::uint32_t(i % 2));
      }
      if (l > 0) {
        level.fpfhRadiusM = 5 * level.voxelM;
        for (int i = 0; i < n * 33; ++i) level.fpfh.push_back(std::uint8_t(rng() % 256));
      }
    }
    pack.workspaces.push_back(ws);
  }
  PackMarker marker;
  marker.id = "M01";
  marker.element = 0;
  marker.workspace = 1;
  marker.sizeM = 0.15;
  marker.T_bim_from_marker =
      markerFrameOnSurface(pack.origin + Vec3d(1.25, -2.5, 1.5), Vec3d(0, 1, 0), 0.15);
  pack.markers.push_back(marker);
  return pack;
}

/// `pack` as the writer writes it.
inline std::string bytesOf(const Pack& pack) {
  std::string bytes;
  serializePack(pack, bytes);
  return bytes;
}

}  // namespace plumb
