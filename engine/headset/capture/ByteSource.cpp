#include "headset/capture/ByteSource.h"

#include <cstring>
#include <filesystem>

#include "headset/common/Error.h"

namespace plumb {

std::string ByteSource::read(std::uint64_t offset, std::size_t count) const {
  if (offset > size() || count > size() - offset)
    throw Error(ErrorCode::Truncated, label_,
                "ends at byte " + std::to_string(size()) + ", before the " + std::to_string(count) +
                    " bytes at byte " + std::to_string(offset));
  std::string bytes(count, '\0');
  if (count > 0) readInside(offset, count, bytes.data());
  return bytes;
}

void MemoryByteSource::readInside(std::uint64_t offset, std::size_t count, char* out) const {
  std::memcpy(out, bytes_.data() + offset, count);
}

FileByteSource::FileByteSource(const std::string& path) : ByteSource(path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(ErrorCode::FileNotFound, path, "no such file in the recording");
  in_.open(path, std::ios::binary | std::ios::ate);
  if (!in_) throw Error(ErrorCode::FileNotFound, path, "cannot be opened");
  const std::streamoff end = in_.tellg();
  if (end < 0) throw Error(ErrorCode::FileUnreadable, path, "read error");
  size_ = std::uint64_t(end);
}

void FileByteSource::readInside(std::uint64_t offset, std::size_t count, char* out) const {
  in_.clear();
  in_.seekg(std::streamoff(offset), std::ios::beg);
  if (!in_.read(out, std::streamsize(count)))
    throw Error(ErrorCode::FileUnreadable, label(),
                "read error at byte " + std::to_string(offset) + " (the file shrank?)");
}

}  // namespace plumb
