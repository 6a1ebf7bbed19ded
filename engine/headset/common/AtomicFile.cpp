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
  const std::filesystem::path target(path);
  std::string pattern =
      (target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path()) /
      ("." + target.filename().string() + ".tmp-XXXXXX");
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) throw Error(ErrorCode::WriteFailed, path, std::strerror(errno));
  const auto fail = [&](int error) {
    ::close(fd);
    ::unlink(name.data());
    throw Error(ErrorCode::WriteFailed, path, std::strerror(error));
  };
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    written += std::size_t(n);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) fail(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(name.data());
    throw Error(ErrorCode::WriteFailed, path, std::strerror(error));
  }
  if (std::rename(name.data(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(name.data());
    throw Error(ErrorCode::WriteFailed, path, std::strerror(error));
  }
}

}  // namespace plumb
