#pragma once
// Zip archives (BCF files are zips), through minizip. Entries use "/" separators; folders are
// entries of their own whose name ends with "/".

#include <string>
#include <vector>

namespace plumb {

struct ZipEntry {
  std::string name;   ///< "folder/file.ext", or "folder/" for a folder.
  std::string bytes;  ///< Empty for a folder.
  bool isFolder() const { return !name.empty() && name.back() == '/'; }
};

/// Every entry, in archive order. Throws Error(FileNotFound) or Error(Corrupt) naming the file.
std::vector<ZipEntry> readZip(const std::string& path);

/// Writes the archive (deflated) to a temporary file beside `path` and renames it over `path`:
/// readers never see a half-written archive. Throws Error(WriteFailed).
void writeZipAtomically(const std::string& path, const std::vector<ZipEntry>& entries);

}  // namespace plumb
