#pragma once
// SHA-256 (FIPS 180-4), self-contained so that the headset engine needs no crypto library.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace plumb {

class Sha256 {
 public:
  using Digest = std::array<std::uint8_t, 32>;

  Sha256();
  void update(const void* data, std::size_t size);
  Digest finish();

  static Digest of(const void* data, std::size_t size);
  static std::string toHex(const Digest& digest);

 private:
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t bufferSize_ = 0;
  std::uint64_t totalBytes_ = 0;
};

}  // namespace plumb
