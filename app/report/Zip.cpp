#include "report/Zip.h"

#include <unistd.h>
#include <unzip.h>
#include <zip.h>

#include <cstdio>
#include <ctime>
#include <filesystem>

#include "headset/common/Error.h"

namespace plumb {

std::vector<ZipEntry> readZip(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw Error(ErrorCode::FileNotFound, path, "no such file");
  unzFile zip = unzOpen(path.c_str());
  if (zip == nullptr) throw Error(ErrorCode::Corrupt, path, "not a zip archive");
  std::vector<ZipEntry> entries;
  const auto fail = [&](const std::string& what) {
    unzClose(zip);
    throw Error(ErrorCode::Corrupt, path, what);
  };
  for (int at = unzGoToFirstFile(zip); at != UNZ_END_OF_LIST_OF_FILE; at = unzGoToNextFile(zip)) {
    if (at != UNZ_OK) fail("the archive's directory is damaged");
    unz_file_info info;
    char name[1024];
    if (unzGetCurrentFileInfo(zip, &info, name, sizeof name, nullptr, 0, nullptr, 0) != UNZ_OK)
      fail("an entry's header is damaged");
    ZipEntry entry{name, {}};
    if (unzOpenCurrentFile(zip) != UNZ_OK) fail(std::string("cannot open entry ") + name);
    entry.bytes.resize(info.uncompressed_size);
    const int read = entry.bytes.empty() ? 0
                                         : unzReadCurrentFile(zip, entry.bytes.data(),
                                                              unsigned(entry.bytes.size()));
    // unzCloseCurrentFile checks the CRC once the entry was read whole.
    if (read != int(entry.bytes.size()) || unzCloseCurrentFile(zip) != UNZ_OK)
      fail(std::string("entry ") + name + " is damaged (short or failed its checksum)");
    entries.push_back(std::move(entry));
  }
  unzClose(zip);
  return entries;
}

void writeZipAtomically(const std::string& path, const std::vector<ZipEntry>& entries) {
  const std::string temporary = path + ".partial-" + std::to_string(getpid());
  zipFile zip = zipOpen(temporary.c_str(), APPEND_STATUS_CREATE);
  if (zip == nullptr) throw Error(ErrorCode::WriteFailed, path, "cannot create the file");
  const auto fail = [&](const std::string& what) {
    zipClose(zip, nullptr);
    std::remove(temporary.c_str());
    throw Error(ErrorCode::WriteFailed, path, what);
  };
  zip_fileinfo info{};
  const std::time_t now = std::time(nullptr);
  const std::tm* t = std::gmtime(&now);
  info.tmz_date = {uInt(t->tm_sec),  uInt(t->tm_min), uInt(t->tm_hour),
                   uInt(t->tm_mday), uInt(t->tm_mon), uInt(t->tm_year + 1900)};
  for (const ZipEntry& e : entries) {
    const int method = e.isFolder() ? 0 : Z_DEFLATED;
    if (zipOpenNewFileInZip(zip, e.name.c_str(), &info, nullptr, 0, nullptr, 0, nullptr, method,
                            Z_DEFAULT_COMPRESSION) != ZIP_OK ||
        (!e.bytes.empty() &&
         zipWriteInFileInZip(zip, e.bytes.data(), unsigned(e.bytes.size())) != ZIP_OK) ||
        zipCloseFileInZip(zip) != ZIP_OK)
      fail("cannot write entry " + e.name);
  }
  if (zipClose(zip, nullptr) != ZIP_OK) {
    std::remove(temporary.c_str());
    throw Error(ErrorCode::WriteFailed, path, "cannot finish the archive");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw Error(ErrorCode::WriteFailed, path, ec.message());
  }
}

}  // namespace plumb
