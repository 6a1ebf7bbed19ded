#include "headset/capture/PlyMesh.h"

#include <cstring>
#include <optional>

#include "headset/capture/RecordingText.h"
#include "headset/common/Error.h"

namespace plumb {
namespace {

enum class Encoding { Ascii, Little, Big };
enum class Scalar { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;
  std::optional<Scalar> countType;  ///< A list: the type of its count.
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::size_t bodyStart = 0;
};

std::optional<Scalar> scalarNamed(std::string_view n) {
  if (n == "char" || n == "int8") return Scalar::Int8;
  if (n == "uchar" || n == "uint8") return Scalar::Uint8;
  if (n == "short" || n == "int16") return Scalar::Int16;
  if (n == "ushort" || n == "uint16") return Scalar::Uint16;
  if (n == "int" || n == "int32") return Scalar::Int32;
  if (n == "uint" || n == "uint32") return Scalar::Uint32;
  if (n == "float" || n == "float32") return Scalar::Float32;
  if (n == "double" || n == "float64") return Scalar::Float64;
  return std::nullopt;
}

std::size_t sizeOf(Scalar s) {
  switch (s) {
    case Scalar::Int8:
    case Scalar::Uint8:
      return 1;
    case Scalar::Int16:
    case Scalar::Uint16:
      return 2;
    case Scalar::Int32:
    case Scalar::Uint32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      break;
  }
  return 8;
}

std::vector<std::string_view> wordsOf(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t' || line[at] == '\r')) ++at;
    std::size_t end = at;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
    if (end > at) out.push_back(line.substr(at, end - at));
    at = end;
  }
  return out;
}

[[noreturn]] void refuse(const std::string& label, const std::string& what) {
  throw Error(ErrorCode::FileUnreadable, label, what);
}

Property propertyOf(const std::vector<std::string_view>& w, const std::string& label) {
  Property p;
  if (w.size() == 5 && w[1] == "list") {
    const auto count = scalarNamed(w[2]);
    const auto type = scalarNamed(w[3]);
    if (!count || !type)
      refuse(label,
             "a list property of unknown types " + std::string(w[2]) + " " + std::string(w[3]));
    p.countType = count;
    p.type = *type;
    p.name = std::string(w[4]);
    return p;
  }
  const auto type = w.size() == 3 ? scalarNamed(w[1]) : std::nullopt;
  if (!type)
    refuse(label, R"(a property is "property TYPE NAME" or "property list COUNT TYPE NAME")");
  p.type = *type;
  p.name = std::string(w[2]);
  return p;
}

Header readHeader(const std::string& bytes, const std::string& label) {
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0)
    refuse(label, "not a PLY file (it does not start with \"ply\")");
  Header h;
  bool format = false;
  for (std::size_t at = bytes.find('\n') + 1; at < bytes.size();) {
    const std::size_t end = bytes.find('\n', at);
    if (end == std::string::npos) break;
    const std::vector<std::string_view> w = wordsOf(std::string_view(bytes).substr(at, end - at));
    at = end + 1;
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (!format) refuse(label, "the header has no format line");
      h.bodyStart = at;
      return h;
    }
    if (w[0] == "format" && w.size() >= 2) {
      format = true;
      if (w[1] == "ascii")
        h.encoding = Encoding::Ascii;
      else if (w[1] == "binary_little_endian")
        h.encoding = Encoding::Little;
      else if (w[1] == "binary_big_endian")
        h.encoding = Encoding::Big;
      else
        refuse(label, "unknown format " + recording::shown(w[1]));
    } else if (w[0] == "element" && w.size() == 3) {
      Element e;
      e.name = std::string(w[1]);
      if (!recording::parseUint64(w[2], e.count))
        refuse(label, "element " + e.name + " has no count");
      h.elements.push_back(std::move(e));
    } else if (w[0] == "property" && !h.elements.empty()) {
      h.elements.back().properties.push_back(propertyOf(w, label));
    } else {
      refuse(label, "unknown header line " + recording::shown(w[0]));
    }
  }
  throw Error(ErrorCode::Truncated, label, "the header has no end_header");
}

/// Reads the body's values one at a time, in the file's encoding.
class BodyReader {
 public:
  BodyReader(const std::string& bytes, const Header& h, const std::string& label)
      : bytes_(bytes), at_(h.bodyStart), encoding_(h.encoding), label_(label) {}

  double next(Scalar type) { return encoding_ == Encoding::Ascii ? nextText() : nextBinary(type); }

 private:
  double nextText() {
    while (at_ < bytes_.size() && std::strchr(" \t\r\n", bytes_[at_]) != nullptr) ++at_;
    std::size_t end = at_;
    while (end < bytes_.size() && std::strchr(" \t\r\n", bytes_[end]) == nullptr) ++end;
    if (end == at_) throw Error(ErrorCode::Truncated, label_, "the body ends early");
    double value = 0;
    if (!recording::parseDouble(std::string_view(bytes_).substr(at_, end - at_), value))
      refuse(label_,
             "not a number: " + recording::shown(std::string_view(bytes_).substr(at_, end - at_)));
    at_ = end;
    return value;
  }
  double nextBinary(Scalar type) {
    const std::size_t n = sizeOf(type);
    if (bytes_.size() - at_ < n) throw Error(ErrorCode::Truncated, label_, "the body ends early");
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + at_, n);
    at_ += n;
    const bool swap = (encoding_ == Encoding::Big) == isLittleEndian();
    if (swap)
      for (std::size_t k = 0; k < n / 2; ++k) std::swap(raw[k], raw[n - 1 - k]);
    return decoded(type, raw);
  }
  static bool isLittleEndian() {
    const std::uint16_t one = 1;
    unsigned char first = 0;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }
  template <typename T>
  static double as(const unsigned char* raw) {
    T value;
    std::memcpy(&value, raw, sizeof value);
    return double(value);
  }
  static double decoded(Scalar type, const unsigned char* raw) {
    switch (type) {
      case Scalar::Int8:
        return as<std::int8_t>(raw);
      case Scalar::Uint8:
        return as<std::uint8_t>(raw);
      case Scalar::Int16:
        return as<std::int16_t>(raw);
      case Scalar::Uint16:
        return as<std::uint16_t>(raw);
      case Scalar::Int32:
        return as<std::int32_t>(raw);
      case Scalar::Uint32:
        return as<std::uint32_t>(raw);
      case Scalar::Float32:
        return as<float>(raw);
      case Scalar::Float64:
        break;
    }
    return as<double>(raw);
  }

  const std::string& bytes_;
  std::size_t at_;
  Encoding encoding_;
  const std::string& label_;
};

/// The index of the property named one of `names` in `e`, or -1.
int propertyIndex(const Element& e, std::initializer_list<const char*> names) {
  for (std::size_t k = 0; k < e.properties.size(); ++k)
    for (const char* n : names)
      if (e.properties[k].name == n) return int(k);
  return -1;
}

void readVertices(const Element& e, BodyReader& body, TriangleMesh& mesh,
                  const std::string& label) {
  const int x = propertyIndex(e, {"x"}), y = propertyIndex(e, {"y"}), z = propertyIndex(e, {"z"});
  if (x < 0 || y < 0 || z < 0) refuse(label, "the vertex element has no x, y and z");
  std::vector<double> row(e.properties.size());
  for (std::uint64_t v = 0; v < e.count; ++v) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if (p.countType) refuse(label, "a vertex property is a list");
      row[k] = body.next(p.type);
    }
    mesh.vertices.emplace_back(float(row[std::size_t(x)]), float(row[std::size_t(y)]),
                               float(row[std::size_t(z)]));
  }
}

void readFaces(const Element& e, BodyReader& body, TriangleMesh& mesh, const std::string& label) {
  const int indices = propertyIndex(e, {"vertex_indices", "vertex_index"});
  if (indices < 0 || !e.properties[std::size_t(indices)].countType)
    refuse(label, "the face element has no list of vertex_indices");
  std::vector<std::uint32_t> corners;
  for (std::uint64_t f = 0; f < e.count; ++f) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if (!p.countType) {
        body.next(p.type);
        continue;
      }
      const double count = body.next(*p.countType);
      if (!(count >= 0 && count <= 1000))
        refuse(label, "face " + std::to_string(f) + " has " + std::to_string(count) + " corners");
      corners.clear();
      for (int c = 0; c < int(count); ++c) {
        const double v = body.next(p.type);
        if (!(v >= 0 && v < double(mesh.vertices.size())))
          refuse(label, "face " + std::to_string(f) + " names vertex " +
                            std::to_string((long long)v) + " of " +
                            std::to_string(mesh.vertices.size()));
        corners.push_back(std::uint32_t(v));
      }
      if (int(k) == indices && corners.size() >= 3) addPolygon(mesh, corners);
    }
  }
}

void skipElement(const Element& e, BodyReader& body, const std::string& label) {
  for (std::uint64_t r = 0; r < e.count; ++r)
    for (const Property& p : e.properties) {
      if (!p.countType) {
        body.next(p.type);
        continue;
      }
      const double count = body.next(*p.countType);
      if (!(count >= 0 && count <= 1e6))
        refuse(label, "a list of " + std::to_string(count) + " in " + e.name);
      for (int c = 0; c < int(count); ++c) body.next(p.type);
    }
}

}  // namespace

TriangleMesh parsePlyMesh(const std::string& bytes, const std::string& label) {
  const Header header = readHeader(bytes, label);
  // Each element row takes at least a byte (binary) or two (text): a count beyond the file's
  // size is a lie, refused before anything is reserved for it.
  for (const Element& e : header.elements)
    if (!e.properties.empty() && e.count > bytes.size())
      throw Error(ErrorCode::Truncated, label,
                  "element " + e.name + " says " + std::to_string(e.count) +
                      " rows, more than the file's " + std::to_string(bytes.size()) + " bytes");
  TriangleMesh mesh;
  BodyReader body(bytes, header, label);
  for (const Element& e : header.elements) {
    if (e.name == "vertex") {
      mesh.vertices.reserve(std::size_t(e.count));
      readVertices(e, body, mesh, label);
    } else if (e.name == "face") {
      readFaces(e, body, mesh, label);
    } else {
      skipElement(e, body, label);
    }
  }
  if (mesh.triangles.empty()) refuse(label, "holds no faces");
  return mesh;
}

TriangleMesh readPlyMesh(const std::string& path) {
  return parsePlyMesh(recording::readWholeFile(path), path);
}

}  // namespace plumb
