#pragma once
// The tar archives of a StreamRecorder recording ("Depth Long Throw.tar", "PV.tar"): listing an
// archive read by position (from its file, one header at a time, or from memory) and writing a
// ustar archive.
//
// The reader understands ustar (POSIX and GNU magic) and plain v7 headers, GNU 'L' long names and
// pax 'path' records. It checks every header checksum and every size against the end of the
// archive before it uses them, so it never reads outside the bytes it was given, and it reads
// only the headers: an entry's data is skipped, however large it says it is.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "headset/capture/ByteSource.h"

namespace plumb {

struct TarEntry {
  std::string name;          ///< Full name inside the archive (ustar prefix joined with '/').
  std::uint64_t offset = 0;  ///< Where the entry's data starts in the archive bytes.
  std::uint64_t size = 0;    ///< Size of the data in bytes (checked to lie inside the archive).
};

struct TarIndex {
  std::vector<TarEntry> files;  ///< Regular files, in archive order.
  /// False when the archive ended at a block boundary without the zero end-of-archive block
  /// (as when the recorder was stopped before closing the archive).
  bool endMarker = false;
  /// With keepCompleteEntries: why the archive stopped early (cut inside a header or an entry's
  /// data); the entries before the cut are listed. Empty when the archive is whole.
  std::string truncation;
};

/// Lists the regular files of the tar archive `archive`; directories, links and other entry types
/// are skipped. The source's label names the archive in errors. When the archive ends inside a
/// header or an entry's data it throws Error(Truncated), or, with `keepCompleteEntries`, stops
/// there and says so in TarIndex::truncation (a recorder that died mid-frame). Throws
/// Error(Corrupt) for a bad checksum or header field, and for a long-name record over 64 KiB.
TarIndex indexTar(const ByteSource& archive, bool keepCompleteEntries = false);
/// The same for an archive held in memory; `label` names it in errors.
TarIndex indexTar(std::string_view archive, const std::string& label,
                  bool keepCompleteEntries = false);

/// Builds a ustar archive in memory, entry by entry; or streams one, when the bytes taken by
/// drain() after each entry go to a file.
class TarWriter {
 public:
  /// Appends a regular file (mode 0644, owner 0) named `name`, at most 255 bytes and split into
  /// ustar prefix and name when longer than 100. `mtimeS` is the modification time in seconds
  /// since 1970. Throws Error(InvalidArgument) for a name that does not fit.
  void add(const std::string& name, std::string_view data, std::uint64_t mtimeS = 0);
  /// Appends the two zero end-of-archive blocks and returns the archive; the writer is then empty.
  std::string finish();
  /// The archive bytes built since the last drain (whole entries); the writer keeps none.
  std::string drain();
  /// Reserves room for `bytes` more archive bytes.
  void reserve(std::size_t bytes) { bytes_.reserve(bytes_.size() + bytes); }

 private:
  std::string bytes_;
};

}  // namespace plumb
