#include "headset/pack/PackReader.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>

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

/// Reads byte ranges of a pack's content, from memory or from the file.
class ContentSource {
 public:
  virtual ~ContentSource() = default;
  virtual void read(std::uint64_t offset, void* out, std::size_t bytes) const = 0;
};

class MemorySource final : public ContentSource {
 public:
  explicit MemorySource(const std::uint8_t* content) : content_(content) {}
  void read(std::uint64_t offset, void* out, std::size_t bytes) const override {
    if (bytes > 0) std::memcpy(out, content_ + offset, bytes);
  }

 private:
  const std::uint8_t* content_;
};

class FileSource final : public ContentSource {
 public:
  explicit FileSource(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw Error(ErrorCode::FileNotFound, path, "cannot open the pack");
  }
  void read(std::uint64_t offset, void* out, std::size_t bytes) const override {
    in_.clear();
    in_.seekg(std::streamoff(kPackHeaderSize + offset));
    if (bytes > 0 && !in_.read(static_cast<char*>(out), std::streamsize(bytes))) {
      throw Error(ErrorCode::Truncated, path_,
                  "the pack ends early (was it changed after it was opened?)");
    }
  }

 private:
  std::string path_;
  mutable std::ifstream in_;
};

class ManifestParser {
 public:
  ManifestParser(std::uint64_t contentSize, std::string label)
      : contentSize_(contentSize), label_(std::move(label)) {}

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
    return {v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
  }

  /// The offset of array `key` of `items` items of `itemBytes`, checked against the content.
  std::uint64_t array(const json& object, const char* key, std::uint64_t items,
                      std::uint64_t itemBytes) const {
    const std::uint64_t offset = count(object, key);
    if (items > contentSize_ / itemBytes)
      fail(std::string("array '") + key + "' is larger than the file");
    const std::uint64_t bytes = items * itemBytes;
    if (offset % 8 != 0 || offset > contentSize_ || bytes > contentSize_ - offset)
      fail(std::string("array '") + key + "' lies outside the content");
    claim(offset, bytes, std::string("array '") + key + "'");
    return offset;
  }

  /// Claims `bytes` of the content at `offset` for `what`. No two arrays, nor an array and the
  /// manifest, may share bytes: a pack whose arrays overlap could ask for far more memory than
  /// it holds.
  void claim(std::uint64_t offset, std::uint64_t bytes, const std::string& what) const {
    if (bytes == 0) return;
    const auto next = claimed_.lower_bound(offset);
    const bool overlapsNext = next != claimed_.end() && next->first < offset + bytes;
    const bool overlapsPrevious = next != claimed_.begin() && std::prev(next)->second > offset;
    if (overlapsNext || overlapsPrevious) fail(what + " overlaps another array or the manifest");
    claimed_.emplace(offset, offset + bytes);
  }

 private:
  mutable std::map<std::uint64_t, std::uint64_t> claimed_;  ///< Offset -> end of each array.
  std::uint64_t contentSize_;
  std::string label_;
};

template <class S>
void readArray(const ContentSource& source, std::uint64_t offset, std::uint64_t items,
               std::size_t perItem, std::vector<S>& out) {
  out.resize(std::size_t(items * perItem));
  source.read(offset, out.data(), out.size() * sizeof(S));
}

// No coordinate in a pack lies this far from the model's origin: a building, not a planet.
constexpr float kFarthestM = 1e5f;

/// Reads `items` vectors and refuses the pack, naming array `what`, when one of them is not
/// finite or has a component beyond `limit`.
void readVectors(const ContentSource& source, std::uint64_t offset, std::uint64_t items,
                 std::vector<Vec3f>& out, const char* what, float limit, const std::string& label) {
  static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Vec3f must be three packed floats");
  readArray(source, offset, items, 1, out);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!out[i].allFinite() || out[i].cwiseAbs().maxCoeff() > limit)
      throw Error(ErrorCode::Corrupt, label,
                  std::string("array '") + what + "' holds a value that is not finite or " +
                      "beyond " + std::to_string(int(limit)) + " at item " + std::to_string(i));
}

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

PackLevelLayout parseLevelLayout(const ManifestParser& m, const json& j, PackLevel& out) {
  PackLevelLayout layout;
  out.voxelM = float(m.number(j, "voxelM"));
  layout.count = m.count(j, "count");
  layout.points = m.array(j, "points", layout.count, 12);
  layout.normals = m.array(j, "normals", layout.count, 12);
  layout.elements = m.array(j, "elements", layout.count, 4);
  layout.hasFpfh = j.contains("fpfh");
  if (layout.hasFpfh) {
    out.fpfhRadiusM = float(m.number(j, "fpfhRadiusM"));
    layout.fpfh = m.array(j, "fpfh", layout.count, 33);
  }
  return layout;
}

/// Reads the arrays of one level that `elements` and `fpfh` ask for.
void readLevelArrays(const ContentSource& source, const PackLevelLayout& layout,
                     std::size_t elementCount, bool elements, bool fpfh, const std::string& label,
                     PackLevel& out) {
  readVectors(source, layout.points, layout.count, out.points, "points", kFarthestM, label);
  readVectors(source, layout.normals, layout.count, out.normals, "normals", 1.01f, label);
  if (elements) {
    readArray(source, layout.elements, layout.count, 1, out.elements);
    for (std::uint32_t e : out.elements) {
      if (e >= elementCount) {
        throw Error(ErrorCode::Corrupt, label,
                    "invalid manifest: a point refers to an element that does not exist");
      }
    }
  }
  if (fpfh && layout.hasFpfh) readArray(source, layout.fpfh, layout.count, 33, out.fpfh);
}

struct ParsedPack {
  Pack pack;
  std::vector<std::array<PackLevelLayout, kPackLevelCount>> layouts;
};

ParsedPack parseManifest(const ContentSource& source, std::uint64_t contentSize,
                         const std::string& label, const PackLoad& load) {
  if (contentSize < 8) throw Error(ErrorCode::Truncated, label, "content too short for a manifest");
  std::uint8_t sizeBytes[8];
  source.read(0, sizeBytes, 8);
  const std::uint64_t manifestSize = readU64(sizeBytes);
  if (manifestSize > contentSize - 8)
    throw Error(ErrorCode::Corrupt, label, "manifest size exceeds the content");
  std::string text(std::size_t(manifestSize), '\0');
  source.read(8, text.data(), text.size());
  json root = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) throw Error(ErrorCode::Corrupt, label, "manifest is not valid JSON");

  const ManifestParser m(contentSize, label);
  m.claim(0, 8 + manifestSize, "the manifest");
  ParsedPack parsed;
  Pack& pack = parsed.pack;
  pack.manifestJson = text;
  if (m.text(root, "format") != "plumbpack") m.fail("not a plumbpack manifest");
  pack.formatVersion = int(m.count(root, "version"));
  pack.createdBy = m.text(root, "createdBy");
  pack.createdAt = m.text(root, "createdAt");
  const json& sourceJson = m.member(root, "source");
  pack.sourceName = m.text(sourceJson, "name");
  pack.sourceSha256 = m.text(sourceJson, "sha256");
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

  if (root.contains("markers")) {  // packs made before markers have none
    const json& markers = root["markers"];
    if (!markers.is_array()) m.fail("'markers' is not an array");
    for (const json& j : markers) {
      PackMarker marker;
      marker.id = m.text(j, "id");
      marker.element = std::uint32_t(m.count(j, "element"));
      const json& workspace = m.member(j, "workspace");
      if (!workspace.is_number_integer()) m.fail("a marker's workspace is not an integer");
      marker.workspace = workspace.get<int>();
      marker.sizeM = m.number(j, "sizeM");
      const json& pose = m.member(j, "T_bim_from_marker");
      if (!pose.is_array() || pose.size() != 16) m.fail("a marker's pose is not 16 numbers");
      for (int k = 0; k < 16; ++k) {
        if (!pose[std::size_t(k)].is_number()) m.fail("a marker's pose is not 16 numbers");
        marker.T_bim_from_marker(k / 4, k % 4) = pose[std::size_t(k)].get<double>();
      }
      pack.markers.push_back(marker);
    }
    try {
      validateMarkers(pack.markers, pack.elements.size());
    } catch (const Error& e) {
      m.fail(e.detail());
    }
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
    const std::uint64_t probeCount = m.count(probes, "count");
    readVectors(source, m.array(probes, "offset", probeCount, 12), probeCount, ws.probes, "probes",
                kFarthestM, label);
    const json& levels = m.member(w, "levels");
    std::array<PackLevelLayout, kPackLevelCount> layout;
    for (int l = 0; l < kPackLevelCount; ++l) {
      PackLevel& level = ws.levels[std::size_t(l)];
      layout[std::size_t(l)] =
          parseLevelLayout(m, m.member(levels, packLevelName(PackLevelId(l))), level);
      const auto id = PackLevelId(l);
      if (id == PackLevelId::Base && !load.baseLevel) continue;
      readLevelArrays(source, layout[std::size_t(l)], pack.elements.size(), load.elements,
                      id != PackLevelId::Coarse || load.coarseFeatures, label, level);
    }
    pack.workspaces.push_back(std::move(ws));
    parsed.layouts.push_back(layout);
  }
  return parsed;
}

struct PackHeader {
  std::uint32_t version = 0;
  std::uint64_t contentSize = 0;
  const std::uint8_t* digest = nullptr;  ///< 32 bytes inside the header.
};

/// Checks the 64-byte header of a file of `size` bytes.
PackHeader checkHeader(const std::uint8_t* data, std::uint64_t size, const std::string& label) {
  if (size < kPackHeaderSize) {
    if (size >= 8 && std::memcmp(data, kPackMagic, 8) == 0)
      throw Error(ErrorCode::Truncated, label, "the file ends inside the pack header");
    throw Error(ErrorCode::FileUnreadable, label, "not a Plumb pack (too short)");
  }
  if (std::memcmp(data, kPackMagic, 8) != 0)
    throw Error(ErrorCode::FileUnreadable, label, "not a Plumb pack (bad magic number)");
  PackHeader header;
  header.version = readU32(data + 8);
  if (header.version > kPackFormatVersion) {
    throw Error(ErrorCode::UnsupportedVersion, label,
                "pack format version " + std::to_string(header.version) +
                    " is newer than this Plumb reads (" + std::to_string(kPackFormatVersion) +
                    "); update Plumb");
  }
  if (header.version == 0)
    throw Error(ErrorCode::Corrupt, label, "pack format version 0 is invalid");
  if (header.version < kPackFormatVersion) {
    throw Error(ErrorCode::UnsupportedVersion, label,
                "pack format version " + std::to_string(header.version) +
                    " was written by an older Plumb; prepare the site again");
  }
  if (readU32(data + 12) != kPackHeaderSize)
    throw Error(ErrorCode::Corrupt, label, "unexpected pack header size");
  header.contentSize = readU64(data + 16);
  const std::uint64_t available = size - kPackHeaderSize;
  if (header.contentSize > available) {
    throw Error(ErrorCode::Truncated, label,
                "the file is truncated: " + std::to_string(available) + " of " +
                    std::to_string(header.contentSize) + " content bytes present");
  }
  if (header.contentSize < available)
    throw Error(ErrorCode::Corrupt, label, "unexpected bytes after the pack content");
  header.digest = data + 24;
  return header;
}

Pack finishPack(ParsedPack& parsed, const PackHeader& header, const Sha256::Digest& digest,
                const std::string& label) {
  if (parsed.pack.formatVersion != int(header.version))
    throw Error(ErrorCode::Corrupt, label, "manifest version differs from the header");
  parsed.pack.contentSha256 = Sha256::toHex(digest);
  return std::move(parsed.pack);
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
  const PackHeader header = checkHeader(data, size, label);
  const std::uint8_t* content = data + kPackHeaderSize;
  const Sha256::Digest digest = Sha256::of(content, std::size_t(header.contentSize));
  if (verifyHash && std::memcmp(digest.data(), header.digest, 32) != 0)
    throw Error(ErrorCode::Corrupt, label, "content hash mismatch (the file is damaged)");
  ParsedPack parsed = parseManifest(MemorySource(content), header.contentSize, label, PackLoad{});
  return finishPack(parsed, header, digest, label);
}

PackFile::PackFile(const std::string& path, const PackLoad& load) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::FileNotFound, path, "cannot open the pack");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(ErrorCode::FileUnreadable, path, "cannot read the pack");
  in.seekg(0, std::ios::beg);
  std::array<std::uint8_t, kPackHeaderSize> headerBytes{};
  const std::size_t headerRead = std::size_t(std::min<std::streamoff>(size, kPackHeaderSize));
  if (!in.read(reinterpret_cast<char*>(headerBytes.data()), std::streamsize(headerRead)))
    throw Error(ErrorCode::FileUnreadable, path, "cannot read the pack");
  const PackHeader header = checkHeader(headerBytes.data(), std::uint64_t(size), path);
  // The content is hashed as it streams past, then only the arrays asked for are read.
  Sha256 hash;
  std::vector<char> chunk(std::size_t(1) << 20);
  for (std::uint64_t left = header.contentSize; left > 0;) {
    const std::size_t n = std::size_t(std::min<std::uint64_t>(left, chunk.size()));
    if (!in.read(chunk.data(), std::streamsize(n)))
      throw Error(ErrorCode::FileUnreadable, path, "cannot read the pack");
    hash.update(chunk.data(), n);
    left -= n;
  }
  const Sha256::Digest digest = hash.finish();
  if (std::memcmp(digest.data(), header.digest, 32) != 0)
    throw Error(ErrorCode::Corrupt, path, "content hash mismatch (the file is damaged)");
  ParsedPack parsed = parseManifest(FileSource(path), header.contentSize, path, load);
  layouts_ = std::move(parsed.layouts);
  pack_ = finishPack(parsed, header, digest, path);
}

PackLevel PackFile::readLevel(std::size_t workspace, PackLevelId level) const {
  if (workspace >= layouts_.size())
    throw Error(ErrorCode::InvalidArgument, path_, "no such workspace in the pack");
  const PackLevel& known = pack_.workspaces[workspace].level(level);
  PackLevel out;
  out.voxelM = known.voxelM;
  out.fpfhRadiusM = known.fpfhRadiusM;
  readLevelArrays(FileSource(path_), layouts_[workspace][std::size_t(level)], pack_.elements.size(),
                  true, true, path_, out);
  return out;
}

Pack readPackFile(const std::string& path) {
  return PackFile(path).takePack();
}

}  // namespace plumb
