#pragma once
// Reading .plumbpack files (see PackFormat.h). Part of the headset engine.
//
// Every structural fact is checked before it is used: magic, version, sizes, the content hash,
// the manifest, and every array's bounds and counts. A bad file raises plumb::Error with
// Truncated, Corrupt, UnsupportedVersion or FileUnreadable and the file's name; it never crashes.
//
// A file is hashed as it streams past and only the arrays asked for are kept, so a headset holds
// what registration needs (the fine and coarse levels) and reads a room's dense base level when
// that room becomes a candidate.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "headset/pack/Pack.h"

namespace plumb {

/// Which arrays are read into memory when a pack is opened. Everything by default.
struct PackLoad {
  bool baseLevel = true;       ///< false: base levels stay empty (see PackFile::readLevel).
  bool elements = true;        ///< Per-point element indices of the loaded levels.
  bool coarseFeatures = true;  ///< The coarse level's FPFH.
};

/// Where one level's arrays lie in a pack's content (byte offsets; 0 bytes when absent).
struct PackLevelLayout {
  std::uint64_t count = 0;
  std::uint64_t points = 0, normals = 0, elements = 0, fpfh = 0;
  bool hasFpfh = false;
};

/// A pack opened from its file: verified, with the arrays asked for in memory and every level
/// readable on demand.
class PackFile {
 public:
  explicit PackFile(const std::string& path, const PackLoad& load = {});

  const std::string& path() const { return path_; }
  const Pack& pack() const { return pack_; }
  /// Hands the loaded pack over; the PackFile can still read levels.
  Pack takePack() { return std::move(pack_); }

  /// One workspace's level, every array of it, read from the file. Raises plumb::Error when
  /// the file has become unreadable or shorter since it was opened.
  PackLevel readLevel(std::size_t workspace, PackLevelId level) const;

 private:
  std::string path_;
  Pack pack_;
  std::vector<std::array<PackLevelLayout, kPackLevelCount>> layouts_;
};

/// Reads and verifies the whole pack at `path`.
Pack readPackFile(const std::string& path);

/// Reads and verifies a pack held in memory; `label` names it in errors. `verifyHash` false
/// skips only the content hash (for fuzzing the structural checks behind it).
Pack readPackBytes(const std::uint8_t* data, std::size_t size, const std::string& label,
                   bool verifyHash = true);

}  // namespace plumb
