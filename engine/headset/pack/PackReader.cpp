#include "headset/pack/PackReader.h"

#include <cstring>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "headset/common/Error.h"
#include "headset/common/Sha256.h"
#include "headset/pack/PackFormat.h"

namespace plumb {
namespace {

using nlohmann::json;

std::uint32_t readU32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}

std::uint64_t readU64(const std::uint8_t* p) {
  return std::uint64_t(readU32(p)) | (std::uint64_t(readU32(p + 4)) << 32);
}

class ManifestParser {
 public:
  ManifestParser(const std::uint8_t* content, std::uint64_t contentSize, std::string label)
      : content_(content), contentSize_(contentSize), label_(std::move(label)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorCode::Corrupt, label_, "invalid manifest: " + what);
  }

  const json& member(const json& object, const char* key) const {
    if (!object.is_object()) fail(std::string("expected an object holding '") + key + "'");
    const auto it = object.find(key);
    if (it == object.end()) fail(std::string("missing '") + key + "'");
    return *it;
  }
  std::string text(const json& object, const char* key) const {
    const json& v = member(object, key);
    if (!v.is_string()) fail(std::string("'") + key + "' is not a string");
    return v.get<std::string>();
  }
  double number(const json& object, const char* key) const {
    const json& v = member(object, key);
    if (!v.is_number()) fail(std::string("'") + key + "' is not a number");
    return v.get<double>();
  }
  std::uint64_t count(const json& object, const char* key) const {
    const json& v = member(object, key);
    if (!v.is_number_unsigned()) fail(std::string("'") + key + "' is not a count");
    return v.get<std::uint64_t>();
  }
  Vec3f vec3(const json& object, const char* key) const {
    const json& v = member(object, key);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
        !v[2].is_number())
      fail(std::string("'") + key + "' is not three numbers");
    return Vec3f(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
  }

  template <class S>
  void scalars(const json& object, const char* key, std::uint64_t items, std::size_t perItem,
               std::vector<S>& out) const {
    const std::uint64_t offset = count(object, key);
    const std::uint64_t itemBytes = sizeof(S) * perItem;
    if (items > contentSize_ / itemBytes)
      fail(std::string("array '") + key + "' is larger than the file");
    const std::uint64_t bytes = items * itemBytes;
    if (offset % 8 != 0 || offset > contentSize_ || bytes > contentSize_ - offset)
      fail(std::string("array '") + key + "' lies outside the content");
    out.resize(std::size_t(items * perItem));
    std::memcpy(out.data(), content_ + offset, std::size_t(bytes));
  }

  void vectors(const json& object, const char* key, std::uint64_t items,
               std::vector<Vec3f>& out) const {
    std::vector<float> flat;
    scalars(object, key, items, 3, flat);
    out.resize(std::size_t(items));
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = Vec3f(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  }

 private:
  const std::uint8_t* content_;
  std::uint64_t contentSize_;
  std::string label_;
};

void parseParameters(const ManifestParser& m, const json& p, PackParameters& out) {
  out.gridM = m.number(p, "gridM");
  out.probeM = m.number(p, "probeM");
  out.rays = int(m.number(p, "rays"));
  out.baseM = m.number(p, "baseM");
  out.fineM = m.number(p, "fineM");
  out.coarseM = m.number(p, "coarseM");
  out.normalRadiusFactor = m.number(p, "normalRadiusFactor");
  out.normalMaxNeighbors = int(m.number(p, "normalMaxNeighbors"));
  out.fpfhRadiusFactor = m.number(p, "fpfhRadiusFactor");
  out.probeClearanceM = m.number(p, "probeClearanceM");
  out.standingHeightM = m.number(p, "standingHeightM");
  out.visibilityRadiusM = m.number(p, "visibilityRadiusM");
  out.visibilityPairsPerProbe = int(m.number(p, "visibilityPairsPerProbe"));
  out.mergeVisibility = m.number(p, "mergeVisibility");
  out.clusterResolution = m.number(p, "clusterResolution");
  out.minWorkspaceProbes = int(m.number(p, "minWorkspaceProbes"));
  out.maxRangeM = m.number(p, "maxRangeM");
  out.seed = m.count(p, "seed");
}

void parseLevel(const ManifestParser& m, const json& j, std::size_t elementCount, PackLevel& out) {
  out.voxelM = float(m.number(j, "voxelM"));
  const std::uint64_t n = m.count(j, "count");
  m.vectors(j, "points", n, out.points);
  m.vectors(j, "normals", n, out.normals);
  m.scalars(j, "elements", n, 1, out.elements);
  for (std::uint32_t e : out.elements) {
    if (e >= elementCount) m.fail("a point refers to an element that does not exist");
  }
  if (j.contains("fpfh")) {
    out.fpfhRadiusM = float(m.number(j, "fpfhRadiusM"));
    m.scalars(j, "fpfh", n, 33, out.fpfh);
  }
}

Pack parseManifest(const std::uint8_t* content, std::uint64_t contentSize,
                   const std::string& label) {
  if (contentSize < 8) throw Error(ErrorCode::Truncated, label, "content too short for a manifest");
  const std::uint64_t manifestSize = readU64(content);
  if (manifestSize > contentSize - 8)
    throw Error(ErrorCode::Corrupt, label, "manifest size exceeds the content");
  const std::string text(reinterpret_cast<const char*>(content + 8), std::size_t(manifestSize));
  json root = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) throw Error(ErrorCode::Corrupt, label, "manifest is not valid JSON");

  const ManifestParser m(content, contentSize, label);
  Pack pack;
  pack.manifestJson = text;
  if (m.text(root, "format") != "plumbpack") m.fail("not a plumbpack manifest");
  pack.formatVersion = int(m.count(root, "version"));
  pack.createdBy = m.text(root, "createdBy");
  pack.createdAt = m.text(root, "createdAt");
  const json& source = m.member(root, "source");
  pack.sourceName = m.text(source, "name");
  pack.sourceSha256 = m.text(source, "sha256");
  m.vec3(root, "origin");  // validates the shape
  const json& originJson = m.member(root, "origin");
  pack.origin =
      Vec3d(originJson[0].get<double>(), originJson[1].get<double>(), originJson[2].get<double>());
  parseParameters(m, m.member(root, "parameters"), pack.parameters);

  const json& elements = m.member(root, "elements");
  if (!elements.is_array()) m.fail("'elements' is not an array");
  pack.elements.reserve(elements.size());
  for (const json& e : elements) {
    if (!e.is_array() || e.size() != 4) m.fail("an element is not [globalId, type, name, storey]");
    for (const json& field : e) {
      if (!field.is_string()) m.fail("an element field is not a string");
    }
    pack.elements.push_back({e[0].get<std::string>(), e[1].get<std::string>(),
                             e[2].get<std::string>(), e[3].get<std::string>()});
  }

  const json& workspaces = m.member(root, "workspaces");
  if (!workspaces.is_array()) m.fail("'workspaces' is not an array");
  for (const json& w : workspaces) {
    PackWorkspace ws;
    ws.name = m.text(w, "name");
    ws.boundsMin = m.vec3(w, "boundsMin");
    ws.boundsMax = m.vec3(w, "boundsMax");
    const json& spaces = m.member(w, "spaces");
    if (!spaces.is_array()) m.fail("'spaces' is not an array");
    for (const json& s : spaces) {
      ws.spaces.push_back({m.text(s, "globalId"), m.text(s, "name"), m.text(s, "longName"),
                           std::uint32_t(m.count(s, "probeCount"))});
    }
    const json& probes = m.member(w, "probes");
    m.vectors(probes, "offset", m.count(probes, "count"), ws.probes);
    const json& levels = m.member(w, "levels");
    for (int l = 0; l < kPackLevelCount; ++l) {
      parseLevel(m, m.member(levels, packLevelName(PackLevelId(l))), pack.elements.size(),
                 ws.levels[std::size_t(l)]);
    }
    pack.workspaces.push_back(std::move(ws));
  }
  return pack;
}

}  // namespace

const char* packLevelName(PackLevelId level) {
  switch (level) {
    case PackLevelId::Base:
      return "base";
    case PackLevelId::Fine:
      return "fine";
    case PackLevelId::Coarse:
      return "coarse";
  }
  return "unknown";
}

Pack readPackBytes(const std::uint8_t* data, std::size_t size, const std::string& label,
                   bool verifyHash) {
  if (size < kPackHeaderSize) {
    if (size >= 8 && std::memcmp(data, kPackMagic, 8) == 0)
      throw Error(ErrorCode::Truncated, label, "the file ends inside the pack header");
    throw Error(ErrorCode::FileUnreadable, label, "not a Plumb pack (too short)");
  }
  if (std::memcmp(data, kPackMagic, 8) != 0)
    throw Error(ErrorCode::FileUnreadable, label, "not a Plumb pack (bad magic number)");
  const std::uint32_t version = readU32(data + 8);
  if (version > kPackFormatVersion) {
    throw Error(ErrorCode::UnsupportedVersion, label,
                "pack format version " + std::to_string(version) +
                    " is newer than this Plumb reads (" + std::to_string(kPackFormatVersion) +
                    "); update Plumb");
  }
  if (version == 0) throw Error(ErrorCode::Corrupt, label, "pack format version 0 is invalid");
  if (readU32(data + 12) != kPackHeaderSize)
    throw Error(ErrorCode::Corrupt, label, "unexpected pack header size");
  const std::uint64_t contentSize = readU64(data + 16);
  const std::uint64_t available = size - kPackHeaderSize;
  if (contentSize > available) {
    throw Error(ErrorCode::Truncated, label,
                "the file is truncated: " + std::to_string(available) + " of " +
                    std::to_string(contentSize) + " content bytes present");
  }
  if (contentSize < available)
    throw Error(ErrorCode::Corrupt, label, "unexpected bytes after the pack content");
  const std::uint8_t* content = data + kPackHeaderSize;
  const Sha256::Digest digest = Sha256::of(content, std::size_t(contentSize));
  if (verifyHash && std::memcmp(digest.data(), data + 24, 32) != 0)
    throw Error(ErrorCode::Corrupt, label, "content hash mismatch (the file is damaged)");
  Pack pack = parseManifest(content, contentSize, label);
  if (pack.formatVersion != int(version))
    throw Error(ErrorCode::Corrupt, label, "manifest version differs from the header");
  pack.contentSha256 = Sha256::toHex(digest);
  return pack;
}

Pack readPackFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::FileNotFound, path, "cannot open the pack");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(ErrorCode::FileUnreadable, path, "cannot read the pack");
  in.seekg(0, std::ios::beg);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw Error(ErrorCode::FileUnreadable, path, "cannot read the pack");
  return readPackBytes(bytes.data(), bytes.size(), path);
}

}  // namespace plumb
