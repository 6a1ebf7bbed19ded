#pragma once
// The .plumbpack binary layout (little-endian), shared by the writer and the reader.
//
//   offset  size  field
//   0       8     magic "PLUMBPAK"
//   8       4     u32 format version (kPackFormatVersion)
//   12      4     u32 header size (64)
//   16      8     u64 content size in bytes
//   24      32    SHA-256 of the content
//   56      8     reserved, zero
//   64      ...   content:
//                   u64 manifest size, manifest (UTF-8 JSON), zero padding to 8 bytes,
//                   then the arrays the manifest points to, each 8-byte aligned.
//
// Manifest array references are {"offset": bytes from the content start, "count": items};
// item sizes: points/normals/probes 12 bytes (3 x f32), elements 4 (u32), fpfh 33 (33 x u8,
// value x kFpfhQuantaPerUnit, see Fpfh.h). Version 1 stored fpfh as 33 x f32; it is no longer read.

#include <cstddef>
#include <cstdint>

namespace plumb {

constexpr char kPackMagic[8] = {'P', 'L', 'U', 'M', 'B', 'P', 'A', 'K'};
constexpr std::uint32_t kPackFormatVersion = 2;
constexpr std::size_t kPackHeaderSize = 64;
constexpr const char* kPackExtension = ".plumbpack";

}  // namespace plumb
