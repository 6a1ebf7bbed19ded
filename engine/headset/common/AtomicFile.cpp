#include "headset/common/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "headset/common/Error.h"

namespace plumb {

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFileWriter file(path);
  file.append(bytes);
  file.commit();
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  const std::string pattern =
      (target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path()) /
      ("." + target.filename().string() + ".tmp-XXXXXX");
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  fd_ = mkstemp(name.data());
  if (fd_ < 0) throw Error(ErrorCode::WriteFailed, path_, std::strerror(errno));
  temporary_ = name.data();
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(temporary_.c_str());
}

void AtomicFileWriter::fail(int error) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temporary_.c_str());
  throw Error(ErrorCode::WriteFailed, path_, std::strerror(error));
}

void AtomicFileWriter::append(std::string_view bytes) {
  if (fd_ < 0) throw Error(ErrorCode::WriteFailed, path_, "the file is already closed");
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    written += std::size_t(n);
  }
  size_ += written;
}

void AtomicFileWriter::commit() {
  if (fd_ < 0) throw Error(ErrorCode::WriteFailed, path_, "the file is already closed");
  if (::fchmod(fd_, 0644) != 0 || ::fsync(fd_) != 0) fail(errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary_.c_str());
    throw Error(ErrorCode::WriteFailed, path_, std::strerror(error));
  }
}

}  // namespace plumb
