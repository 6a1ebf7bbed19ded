#pragma once
// Bytes read by position, from a file or from memory: how the recording readers reach an
// archive of any length without holding it whole. A long session's depth archive is read one
// header and one image at a time.

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

namespace plumb {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  ByteSource(const ByteSource&) = delete;
  ByteSource& operator=(const ByteSource&) = delete;

  /// Size in bytes.
  virtual std::uint64_t size() const = 0;
  /// `count` bytes at `offset`. Throws Error(Truncated, label()) when they lie beyond the end,
  /// and Error(FileUnreadable, label()) when reading fails.
  std::string read(std::uint64_t offset, std::size_t count) const;
  /// Names the bytes in errors: the file's path.
  const std::string& label() const { return label_; }

 protected:
  explicit ByteSource(std::string label) : label_(std::move(label)) {}
  /// Reads `count` bytes at `offset`, which read() has checked lie within size().
  virtual void readInside(std::uint64_t offset, std::size_t count, char* out) const = 0;

 private:
  std::string label_;
};

/// Bytes held by the caller, who keeps them alive as long as the source.
class MemoryByteSource final : public ByteSource {
 public:
  MemoryByteSource(std::string_view bytes, std::string label)
      : ByteSource(std::move(label)), bytes_(bytes) {}
  std::uint64_t size() const override { return bytes_.size(); }

 private:
  void readInside(std::uint64_t offset, std::size_t count, char* out) const override;
  std::string_view bytes_;
};

/// A file opened for reading. Not safe to read from two threads at once.
class FileByteSource final : public ByteSource {
 public:
  /// Throws Error(FileNotFound, path) when there is no regular file at `path` or it cannot be
  /// opened, and Error(FileUnreadable, path) when its size cannot be read.
  explicit FileByteSource(const std::string& path);
  std::uint64_t size() const override { return size_; }

 private:
  void readInside(std::uint64_t offset, std::size_t count, char* out) const override;
  mutable std::ifstream in_;
  std::uint64_t size_ = 0;
};

}  // namespace plumb
