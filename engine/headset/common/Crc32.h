#pragma once
// CRC-32 (IEEE 802.3, as zip and PNG use it): the checksum of each session log record.

#include <cstddef>
#include <cstdint>

namespace plumb {

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace plumb
