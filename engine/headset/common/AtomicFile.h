#pragma once
// Writing a file so that readers see either the old file or the complete new one, never a
// half-written one: the bytes go to a temporary file in the same folder, are flushed to disk,
// and the temporary is renamed over the target. The temporary is made by mkstemp, so it is a
// new file of ours, never a link someone left under its name.

#include <cstdint>
#include <string>
#include <string_view>

namespace plumb {

/// Throws Error(WriteFailed, path, reason); on failure the target is left untouched and the
/// temporary removed.
void writeFileAtomically(const std::string& path, std::string_view bytes);

/// The same for a file written piece by piece (a long recording's archive): the pieces go to
/// the temporary as they come, so memory holds none of them. Every error throws
/// Error(WriteFailed, path, reason). A writer destroyed before commit() removes its temporary
/// and leaves the target as it was.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void append(std::string_view bytes);
  /// Flushes the temporary to disk and renames it over the target; the writer is then closed.
  void commit();
  /// Bytes appended so far.
  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(int error);

  std::string path_;
  std::string temporary_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace plumb
