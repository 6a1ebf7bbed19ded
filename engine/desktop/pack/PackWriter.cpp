#include "desktop/pack/PackWriter.h"

#include <cstring>
#include <nlohmann/json.hpp>

#include "headset/common/AtomicFile.h"
#include "headset/common/Sha256.h"
#include "headset/pack/PackFormat.h"

namespace plumb {
namespace {

using nlohmann::json;

class BlobWriter {
 public:
  /// Appends raw bytes, 8-byte aligned; returns their offset within the blob.
  std::uint64_t append(const void* data, std::size_t size) {
    const std::uint64_t at = bytes_.size();
    bytes_.append(static_cast<const char*>(data), size);
    bytes_.append((8 - bytes_.size() % 8) % 8, '\0');
    return at;
  }
  std::uint64_t vectors(const std::vector<Vec3f>& v) {
    std::vector<float> flat;
    flat.reserve(v.size() * 3);
    for (const Vec3f& p : v) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
    return append(flat.data(), flat.size() * sizeof(float));
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

json vec(const Vec3f& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json parametersJson(const PackParameters& p) {
  return {{"gridM", p.gridM},
          {"probeM", p.probeM},
          {"rays", p.rays},
          {"baseM", p.baseM},
          {"fineM", p.fineM},
          {"coarseM", p.coarseM},
          {"normalRadiusFactor", p.normalRadiusFactor},
          {"normalMaxNeighbors", p.normalMaxNeighbors},
          {"fpfhRadiusFactor", p.fpfhRadiusFactor},
          {"probeClearanceM", p.probeClearanceM},
          {"standingHeightM", p.standingHeightM},
          {"visibilityRadiusM", p.visibilityRadiusM},
          {"visibilityPairsPerProbe", p.visibilityPairsPerProbe},
          {"mergeVisibility", p.mergeVisibility},
          {"clusterResolution", p.clusterResolution},
          {"minWorkspaceProbes", p.minWorkspaceProbes},
          {"maxRangeM", p.maxRangeM},
          {"seed", p.seed}};
}

void writeLittleEndian(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(char((value >> (8 * i)) & 0xFF));
}

}  // namespace

std::string serializePack(const Pack& pack, std::string& bytes) {
  // Arrays first (offsets relative to the blob), then the manifest, whose size fixes where the
  // blob starts; offsets are rebased once the manifest length is known.
  BlobWriter blob;
  json workspaces = json::array();
  std::size_t totals[kPackLevelCount] = {0, 0, 0};
  std::size_t probeTotal = 0;
  for (const PackWorkspace& ws : pack.workspaces) {
    json w;
    w["name"] = ws.name;
    w["boundsMin"] = vec(ws.boundsMin);
    w["boundsMax"] = vec(ws.boundsMax);
    json spaces = json::array();
    for (const PackSpaceLink& s : ws.spaces)
      spaces.push_back({{"globalId", s.globalId},
                        {"name", s.name},
                        {"longName", s.longName},
                        {"probeCount", s.probeCount}});
    w["spaces"] = spaces;
    w["probes"] = {{"count", ws.probes.size()}, {"offset", blob.vectors(ws.probes)}};
    probeTotal += ws.probes.size();
    json levels;
    for (int l = 0; l < kPackLevelCount; ++l) {
      const PackLevel& level = ws.levels[std::size_t(l)];
      json j = {{"voxelM", level.voxelM},
                {"count", level.points.size()},
                {"points", blob.vectors(level.points)},
                {"normals", blob.vectors(level.normals)},
                {"elements", blob.append(level.elements.data(), level.elements.size() * 4)}};
      if (!level.fpfh.empty()) {
        j["fpfhRadiusM"] = level.fpfhRadiusM;
        j["fpfh"] = blob.append(level.fpfh.data(), level.fpfh.size());
      }
      totals[l] += level.points.size();
      levels[packLevelName(PackLevelId(l))] = j;
    }
    w["levels"] = levels;
    workspaces.push_back(std::move(w));
  }
  json elements = json::array();
  for (const PackElement& e : pack.elements)
    elements.push_back(json::array({e.globalId, e.type, e.name, e.storey}));

  json manifest;
  manifest["format"] = "plumbpack";
  manifest["version"] = kPackFormatVersion;
  manifest["createdBy"] = pack.createdBy;
  manifest["createdAt"] = pack.createdAt;
  manifest["source"] = {{"name", pack.sourceName}, {"sha256", pack.sourceSha256}};
  manifest["frame"] =
      "BIM frame (model world, metres, Z up); stored coordinates are relative to origin";
  manifest["origin"] = json::array({pack.origin.x(), pack.origin.y(), pack.origin.z()});
  manifest["parameters"] = parametersJson(pack.parameters);
  const PackParameters& p = pack.parameters;
  manifest["features"] = {
      {"descriptor", "FPFH"},
      {"bins", 33},
      {"encoding", "u8 per bin, value x 2.55"},
      {"normals",
       {{"radius", "normalRadiusFactor x voxelM"}, {"maxNeighbors", p.normalMaxNeighbors}}},
      {"radiusM",
       {{"fine", p.fpfhRadiusFactor * p.fineM}, {"coarse", p.fpfhRadiusFactor * p.coarseM}}}};
  manifest["summary"] = {
      {"workspaces", pack.workspaces.size()},
      {"probes", probeTotal},
      {"elements", pack.elements.size()},
      {"points", {{"base", totals[0]}, {"fine", totals[1]}, {"coarse", totals[2]}}}};
  manifest["elements"] = elements;
  manifest["workspaces"] = workspaces;
  validateMarkers(pack.markers, pack.elements.size());
  json markers = json::array();
  for (const PackMarker& m : pack.markers) {
    json pose = json::array();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose.push_back(m.T_bim_from_marker(r, c));
    markers.push_back({{"id", m.id},
                       {"element", m.element},
                       {"workspace", m.workspace},
                       {"sizeM", m.sizeM},
                       {"T_bim_from_marker", pose}});
  }
  manifest["markers"] = markers;

  // Rebase offsets: the blob starts after the u64 size, the manifest and its padding. The
  // manifest's own length depends on the offsets' digits, so iterate until it is stable.
  std::uint64_t shift = 0;
  std::string text;
  for (int iteration = 0; iteration < 8; ++iteration) {
    json rebased = manifest;
    for (json& w : rebased["workspaces"]) {
      w["probes"]["offset"] = w["probes"]["offset"].get<std::uint64_t>() + shift;
      for (auto& [name, level] : w["levels"].items()) {
        for (const char* key : {"points", "normals", "elements", "fpfh"}) {
          if (level.contains(key)) level[key] = level[key].get<std::uint64_t>() + shift;
        }
      }
    }
    text = rebased.dump();
    const std::uint64_t start = 8 + text.size();
    const std::uint64_t aligned = start + (8 - start % 8) % 8;
    if (aligned <= shift) break;  // the blob starts at `shift`, past the manifest
    shift = aligned;
  }
  std::string content;
  writeLittleEndian(content, text.size(), 8);
  content += text;
  content.append(std::size_t(shift - content.size()), '\0');
  content += blob.bytes();

  const Sha256::Digest digest = Sha256::of(content.data(), content.size());
  bytes.clear();
  bytes.append(kPackMagic, 8);
  writeLittleEndian(bytes, kPackFormatVersion, 4);
  writeLittleEndian(bytes, kPackHeaderSize, 4);
  writeLittleEndian(bytes, content.size(), 8);
  bytes.append(reinterpret_cast<const char*>(digest.data()), digest.size());
  writeLittleEndian(bytes, 0, 8);
  bytes += content;
  return Sha256::toHex(digest);
}

std::string writePackFile(const Pack& pack, const std::string& path) {
  std::string bytes;
  const std::string hash = serializePack(pack, bytes);
  writeFileAtomically(path, bytes);
  return hash;
}

}  // namespace plumb
