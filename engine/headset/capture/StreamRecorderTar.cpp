#include "headset/capture/StreamRecorderTar.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "headset/common/Error.h"

namespace plumb {
namespace {

constexpr std::size_t kBlock = 512;
/// A GNU long name or a pax header is a few hundred bytes; more is not a name.
constexpr std::uint64_t kMaxNameRecordBytes = std::uint64_t{64} * 1024;

// Header fields: offset and width in bytes.
constexpr std::size_t kNameAt = 0, kNameLen = 100;
constexpr std::size_t kModeAt = 100, kUidAt = 108, kGidAt = 116, kIdLen = 8;
constexpr std::size_t kSizeAt = 124, kSizeLen = 12;
constexpr std::size_t kMtimeAt = 136, kMtimeLen = 12;
constexpr std::size_t kChecksumAt = 148, kChecksumLen = 8;
constexpr std::size_t kTypeAt = 156;
constexpr std::size_t kMagicAt = 257, kVersionAt = 263;
constexpr std::size_t kDevMajorAt = 329, kDevMinorAt = 337;
constexpr std::size_t kPrefixAt = 345, kPrefixLen = 155;

using Byte = unsigned char;

/// A NUL-terminated field of at most `width` bytes.
std::string fieldText(const Byte* field, std::size_t width) {
  const Byte* end = std::find(field, field + width, Byte(0));
  return {reinterpret_cast<const char*>(field), std::size_t(end - field)};
}

/// A numeric header field: octal digits (leading spaces, ended by NUL or space) or GNU base-256
/// (first byte 0x80). False when the field holds anything else or a value of 2^63 or more.
bool parseNumber(const Byte* field, std::size_t width, std::uint64_t& value) {
  value = 0;
  if (field[0] & 0x80) {
    if (field[0] != 0x80) return false;  // negative or more than 2^88: never a valid size
    for (std::size_t i = 1; i < width; ++i) {
      if (value > (std::numeric_limits<std::uint64_t>::max() >> 9)) return false;
      value = (value << 8) | field[i];
    }
    return value < (std::uint64_t(1) << 63);
  }
  std::size_t i = 0;
  while (i < width && field[i] == ' ') ++i;
  const std::size_t first = i;
  while (i < width && field[i] >= '0' && field[i] <= '7') {
    value = (value << 3) | std::uint64_t(field[i] - '0');  // at most 12 digits: no overflow
    ++i;
  }
  if (i == first) return false;
  for (; i < width; ++i) {
    if (field[i] != ' ' && field[i] != '\0') return false;
  }
  return true;
}

bool allZero(const Byte* block) {
  return std::all_of(block, block + kBlock, [](Byte b) { return b == 0; });
}

/// The stored checksum matches the header's byte sum (unsigned, as POSIX says, or signed, as
/// some old writers computed it), the checksum field counted as spaces.
bool checksumMatches(const Byte* block) {
  std::uint64_t stored = 0;
  if (!parseNumber(block + kChecksumAt, kChecksumLen, stored)) return false;
  std::int64_t unsignedSum = 0, signedSum = 0;
  for (std::size_t i = 0; i < kBlock; ++i) {
    const bool inField = i >= kChecksumAt && i < kChecksumAt + kChecksumLen;
    const Byte b = inField ? Byte(' ') : block[i];
    unsignedSum += b;
    signedSum += static_cast<signed char>(b);
  }
  return std::int64_t(stored) == unsignedSum || std::int64_t(stored) == signedSum;
}

std::string headerName(const Byte* block) {
  std::string name = fieldText(block + kNameAt, kNameLen);
  // POSIX ustar ("ustar\0") has a prefix field; GNU ("ustar ") uses that room for other things.
  if (std::memcmp(block + kMagicAt, "ustar\0", 6) == 0) {
    const std::string prefix = fieldText(block + kPrefixAt, kPrefixLen);
    if (!prefix.empty()) name = prefix + "/" + name;
  }
  return name;
}

/// The "path" record of a pax extended header, or "" when it has none.
std::string paxPath(std::string_view data, const std::string& label, std::uint64_t at) {
  std::string path;
  std::size_t i = 0;
  while (i < data.size()) {
    if (data[i] == '\0') break;  // padding after the last record
    std::size_t length = 0, j = i;
    while (j < data.size() && data[j] >= '0' && data[j] <= '9' && length < data.size()) {
      length = length * 10 + std::size_t(data[j] - '0');
      ++j;
    }
    if (j == i || j >= data.size() || data[j] != ' ' || length <= j - i + 1 ||
        length > data.size() - i || data[i + length - 1] != '\n')
      throw Error(ErrorCode::Corrupt, label,
                  "malformed pax header record at byte " + std::to_string(at + i));
    const std::string_view record = data.substr(j + 1, length - (j - i) - 2);
    const std::size_t equals = record.find('=');
    if (equals != std::string_view::npos && record.substr(0, equals) == "path")
      path = std::string(record.substr(equals + 1));
    i += length;
  }
  return path;
}

void writeOctal(char* field, std::size_t width, std::uint64_t value) {
  // width - 1 zero-padded digits, then NUL.
  for (std::size_t i = width - 1; i-- > 0;) {
    field[i] = char('0' + (value & 7));
    value >>= 3;
  }
  field[width - 1] = '\0';
}

}  // namespace

TarIndex indexTar(const ByteSource& archive, bool keepCompleteEntries) {
  const std::string& label = archive.label();
  const std::uint64_t archiveSize = archive.size();
  TarIndex index;
  // A cut archive: thrown, or noted and the listing stops.
  const auto cut = [&](const std::string& why) {
    if (!keepCompleteEntries) throw Error(ErrorCode::Truncated, label, why);
    index.truncation = why;
  };
  std::uint64_t pos = 0;
  std::string pendingName;  // from a GNU 'L' entry or a pax 'path' record, for the next entry
  bool pending = false;
  while (true) {
    if (pos == archiveSize) {
      if (pending) cut("the archive ends after a long-name entry, before the entry it names");
      index.endMarker = false;
      break;
    }
    if (archiveSize - pos < kBlock) {
      cut("the archive ends inside the header at byte " + std::to_string(pos) + " (" +
          std::to_string(archiveSize - pos) + " of 512 bytes)");
      break;
    }
    const std::string header = archive.read(pos, kBlock);
    const Byte* block = reinterpret_cast<const Byte*>(header.data());
    if (allZero(block)) {
      index.endMarker = true;
      break;
    }
    if (!checksumMatches(block))
      throw Error(ErrorCode::Corrupt, label, "bad header checksum at byte " + std::to_string(pos));
    std::uint64_t size = 0;
    if (!parseNumber(block + kSizeAt, kSizeLen, size))
      throw Error(ErrorCode::Corrupt, label,
                  "bad size field in the header at byte " + std::to_string(pos));
    const std::uint64_t dataAt = pos + kBlock;
    const std::uint64_t padded = (size + kBlock - 1) / kBlock * kBlock;
    std::string name = headerName(block);
    // The data must be there; only the zero padding after the last entry may be cut.
    const bool paddingCut = padded > archiveSize - dataAt;
    if (size > archiveSize - dataAt) {
      cut("entry '" + name + "' at byte " + std::to_string(pos) + " declares " +
          std::to_string(size) + " bytes but the archive ends " +
          std::to_string(archiveSize - dataAt) + " bytes after its header");
      break;
    }
    if (paddingCut) cut("the archive ends inside the padding of entry '" + name + "'");
    const char type = char(block[kTypeAt]);
    const bool names = type == 'L' || type == 'x';
    if (names && size > kMaxNameRecordBytes)
      throw Error(ErrorCode::Corrupt, label,
                  "the long-name entry at byte " + std::to_string(pos) + " declares " +
                      std::to_string(size) + " bytes (at most " +
                      std::to_string(kMaxNameRecordBytes) + ")");
    if (type == 'L') {
      const std::string data = archive.read(dataAt, std::size_t(size));
      pendingName = data.substr(0, data.find('\0'));
      pending = true;
    } else if (type == 'x') {
      const std::string path = paxPath(archive.read(dataAt, std::size_t(size)), label, dataAt);
      if (!path.empty()) {
        pendingName = path;
        pending = true;
      }
    } else if (type == 'g' || type == 'K') {
      // Global pax header, GNU long link name: nothing we use.
    } else {
      if (pending) name = pendingName;
      pending = false;
      const bool regular = type == '0' || type == '\0' || type == '7';
      if (regular && !name.empty() && name.back() != '/')
        index.files.push_back({name, dataAt, size});
    }
    if (paddingCut) break;
    pos = dataAt + padded;
  }
  return index;
}

TarIndex indexTar(std::string_view archive, const std::string& label, bool keepCompleteEntries) {
  return indexTar(MemoryByteSource(archive, label), keepCompleteEntries);
}

void TarWriter::add(const std::string& name, std::string_view data, std::uint64_t mtimeS) {
  std::string prefix, shortName = name;
  if (name.empty()) throw Error(ErrorCode::InvalidArgument, {}, "empty tar entry name");
  if (name.size() > kNameLen) {
    // Split at a '/' so that the prefix fits 155 bytes and the rest 100.
    std::size_t split = std::string::npos;
    for (std::size_t i = 0; i < name.size() && i <= kPrefixLen; ++i) {
      if (name[i] == '/' && name.size() - i - 1 <= kNameLen && name.size() - i - 1 > 0) {
        split = i;
        break;
      }
    }
    if (split == std::string::npos)
      throw Error(ErrorCode::InvalidArgument, {}, "tar entry name too long: '" + name + "'");
    prefix = name.substr(0, split);
    shortName = name.substr(split + 1);
  }
  char header[kBlock] = {};
  std::copy_n(shortName.data(), shortName.size(), header + kNameAt);
  writeOctal(header + kModeAt, kIdLen, 0644);
  writeOctal(header + kUidAt, kIdLen, 0);
  writeOctal(header + kGidAt, kIdLen, 0);
  const std::uint64_t size = data.size();
  if (size < (std::uint64_t(1) << 33)) {
    writeOctal(header + kSizeAt, kSizeLen, size);
  } else {  // GNU base-256 for 8 GiB and more
    header[kSizeAt] = char(0x80);
    for (std::size_t i = 0; i < 8; ++i) header[kSizeAt + kSizeLen - 1 - i] = char(size >> (8 * i));
  }
  writeOctal(header + kMtimeAt, kMtimeLen, std::min<std::uint64_t>(mtimeS, 077777777777));
  header[kTypeAt] = '0';
  std::copy_n("ustar\0", 6, header + kMagicAt);
  std::copy_n("00", 2, header + kVersionAt);
  writeOctal(header + kDevMajorAt, kIdLen, 0);
  writeOctal(header + kDevMinorAt, kIdLen, 0);
  std::copy_n(prefix.data(), prefix.size(), header + kPrefixAt);
  std::memset(header + kChecksumAt, ' ', kChecksumLen);
  std::uint64_t sum = 0;
  for (char c : header) sum += Byte(c);
  writeOctal(header + kChecksumAt, 7, sum);  // six digits, NUL, and the space already there
  bytes_.append(header, kBlock);
  bytes_.append(data.data(), data.size());
  bytes_.append((kBlock - data.size() % kBlock) % kBlock, '\0');
}

std::string TarWriter::finish() {
  bytes_.append(2 * kBlock, '\0');
  return drain();
}

std::string TarWriter::drain() {
  std::string out = std::move(bytes_);
  bytes_.clear();
  return out;
}

}  // namespace plumb
