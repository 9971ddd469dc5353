#include "shapes/ply_reader.h"

#include <fmt/format.h>

#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>

#include "core/file_path.h"

namespace entropic {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<PlyType> parse_type(const std::string& s) {
  if (s == "char" || s == "int8") return PlyType::Int8;
  if (s == "uchar" || s == "uint8") return PlyType::UInt8;
  if (s == "short" || s == "int16") return PlyType::Int16;
  if (s == "ushort" || s == "uint16") return PlyType::UInt16;
  if (s == "int" || s == "int32") return PlyType::Int32;
  if (s == "uint" || s == "uint32") return PlyType::UInt32;
  if (s == "float" || s == "float32") return PlyType::Float32;
  if (s == "double" || s == "float64") return PlyType::Float64;
  return std::nullopt;
}

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

struct PlyProperty {
  std::string name;
  PlyType type;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  size_t data_offset = 0;
};

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw PlyError(path + ": " + message);
}

// The fewest bytes one instance of `e` takes: a value and a separator per property in ASCII,
// the fixed sizes (and list counts) in binary.
size_t min_element_bytes(const PlyElement& e, PlyFormat format) {
  size_t bytes = 0;
  for (const PlyProperty& p : e.properties)
    bytes += format == PlyFormat::Ascii ? 2 : type_size(p.is_list ? p.count_type : p.type);
  return bytes;
}

// Counts are checked against the data before anything is allocated for them: a small file
// claiming 10^9 vertices is an error, not gigabytes of zeros.
void check_counts_fit(const std::string& path, const PlyHeader& header, size_t data_bytes) {
  // The last ASCII value needs no separator after it.
  double needed = header.format == PlyFormat::Ascii ? -1 : 0;
  for (const PlyElement& e : header.elements)
    needed += double(e.count) * double(min_element_bytes(e, header.format));
  if (needed > double(data_bytes))
    fail(path, fmt::format("the PLY header's element counts need at least {:.0f} bytes of data, "
                           "but the file has {}", needed, data_bytes));
}

PlyHeader parse_header(const std::string& path, const std::string& data) {
  PlyHeader header;
  size_t pos = 0;
  bool has_format = false;
  int line_number = 0;
  while (true) {
    size_t end = data.find('\n', pos);
    if (end == std::string::npos) fail(path, "PLY header has no end_header line");
    std::string line = data.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = end + 1;
    ++line_number;
    std::istringstream in(line);
    std::string keyword;
    in >> keyword;
    if (line_number == 1) {
      if (keyword != "ply") fail(path, "not a PLY file (it does not start with \"ply\")");
      continue;
    }
    auto bad_line = [&]() { fail(path, fmt::format("bad PLY header line {}: '{}'", line_number, line)); };
    if (keyword == "end_header") break;
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string name, version;
      in >> name >> version;
      if (name == "ascii") header.format = PlyFormat::Ascii;
      else if (name == "binary_little_endian") header.format = PlyFormat::BinaryLittleEndian;
      else if (name == "binary_big_endian") header.format = PlyFormat::BinaryBigEndian;
      else fail(path, fmt::format("unknown PLY format '{}'", name));
      has_format = true;
    } else if (keyword == "element") {
      PlyElement e;
      long long count = -1;
      in >> e.name >> count;
      if (e.name.empty() || count < 0 || !(in >> std::ws).eof()) bad_line();
      e.count = size_t(count);
      header.elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (header.elements.empty()) bad_line();
      PlyProperty p;
      std::string type;
      in >> type;
      if (type == "list") {
        std::string count_type, item_type;
        in >> count_type >> item_type >> p.name;
        auto ct = parse_type(count_type), it = parse_type(item_type);
        if (!ct || !it || p.name.empty()) bad_line();
        p.is_list = true;
        p.count_type = *ct;
        p.type = *it;
      } else {
        auto t = parse_type(type);
        in >> p.name;
        if (!t || p.name.empty()) bad_line();
        p.type = *t;
      }
      header.elements.back().properties.push_back(std::move(p));
    } else {
      bad_line();
    }
  }
  if (!has_format) fail(path, "PLY header has no format line");
  header.data_offset = pos;
  check_counts_fit(path, header, data.size() - pos);
  return header;
}

// Whitespace-separated numbers of an ASCII body.
class AsciiSource {
 public:
  AsciiSource(const std::string& path, const std::string& data, size_t pos)
      : path_(path), cur_(data.data() + pos), end_(data.data() + data.size()) {}
  double read(PlyType) {
    while (cur_ < end_ && (*cur_ == ' ' || *cur_ == '\t' || *cur_ == '\n' || *cur_ == '\r'))
      ++cur_;
    if (cur_ == end_) fail(path_, "unexpected end of PLY data");
    double v = 0;
    auto [next, ec] = std::from_chars(cur_, end_, v);
    if (ec != std::errc()) {
      const char* stop = cur_;
      while (stop < end_ && !std::isspace((unsigned char)*stop)) ++stop;
      fail(path_, fmt::format("bad number '{}' in PLY data", std::string(cur_, stop)));
    }
    cur_ = next;
    return v;
  }
  size_t remaining() const { return size_t(end_ - cur_); }

 private:
  const std::string& path_;
  const char* cur_;
  const char* end_;
};

// Fixed-size binary values; `swap` when the file's byte order is not the machine's.
class BinarySource {
 public:
  BinarySource(const std::string& path, const std::string& data, size_t pos, bool swap)
      : path_(path), cur_(data.data() + pos), end_(data.data() + data.size()), swap_(swap) {}
  double read(PlyType t) {
    size_t n = type_size(t);
    if (size_t(end_ - cur_) < n) fail(path_, "unexpected end of PLY data");
    unsigned char bytes[8];
    std::memcpy(bytes, cur_, n);
    cur_ += n;
    if (swap_)
      for (size_t i = 0; i < n / 2; ++i) std::swap(bytes[i], bytes[n - 1 - i]);
    switch (t) {
      case PlyType::Int8: return as<int8_t>(bytes);
      case PlyType::UInt8: return as<uint8_t>(bytes);
      case PlyType::Int16: return as<int16_t>(bytes);
      case PlyType::UInt16: return as<uint16_t>(bytes);
      case PlyType::Int32: return as<int32_t>(bytes);
      case PlyType::UInt32: return as<uint32_t>(bytes);
      case PlyType::Float32: return as<float>(bytes);
      case PlyType::Float64: return as<double>(bytes);
    }
    return 0;
  }
  size_t remaining() const { return size_t(end_ - cur_); }

 private:
  template <typename T> static double as(const unsigned char* bytes) {
    T v;
    std::memcpy(&v, bytes, sizeof(T));
    return double(v);
  }
  const std::string& path_;
  const char* cur_;
  const char* end_;
  bool swap_;
};

// Which vertex property feeds which mesh attribute.
enum class VertexRole { Ignored, X, Y, Z, NX, NY, NZ, U, V };

VertexRole vertex_role(const std::string& name) {
  if (name == "x") return VertexRole::X;
  if (name == "y") return VertexRole::Y;
  if (name == "z") return VertexRole::Z;
  if (name == "nx") return VertexRole::NX;
  if (name == "ny") return VertexRole::NY;
  if (name == "nz") return VertexRole::NZ;
  if (name == "u" || name == "s" || name == "texture_u" || name == "texture_s")
    return VertexRole::U;
  if (name == "v" || name == "t" || name == "texture_v" || name == "texture_t")
    return VertexRole::V;
  return VertexRole::Ignored;
}

// A list's length: a whole number no larger than the bytes left, since every item takes at
// least one (a NaN, infinite or huge count would otherwise be converted to an integer).
template <typename Source>
size_t read_list_length(Source& src, const PlyProperty& p, const std::string& path) {
  double n = src.read(p.count_type);
  if (!(n >= 0 && n <= double(src.remaining()) && n == std::floor(n)))
    fail(path, fmt::format("PLY list '{}' has length {}, which is not a whole number within the "
                           "{} bytes left in the file", p.name, n, src.remaining()));
  return size_t(n);
}

template <typename Source>
void skip_property(Source& src, const PlyProperty& p, const std::string& path) {
  if (!p.is_list) {
    src.read(p.type);
    return;
  }
  size_t n = read_list_length(src, p, path);
  for (size_t i = 0; i < n; ++i) src.read(p.type);
}

template <typename Source>
void read_vertices(Source& src, const PlyElement& e, const std::string& path, PlyMesh* mesh) {
  std::vector<VertexRole> roles;
  bool has[9] = {};
  for (const PlyProperty& p : e.properties) {
    roles.push_back(p.is_list ? VertexRole::Ignored : vertex_role(p.name));
    has[int(roles.back())] = true;
  }
  if (!has[int(VertexRole::X)] || !has[int(VertexRole::Y)] || !has[int(VertexRole::Z)])
    fail(path, "PLY vertex element lacks x, y or z");
  bool normals = has[int(VertexRole::NX)] && has[int(VertexRole::NY)] && has[int(VertexRole::NZ)];
  bool uvs = has[int(VertexRole::U)] && has[int(VertexRole::V)];
  mesh->positions.resize(e.count);
  if (normals) mesh->normals.resize(e.count);
  if (uvs) mesh->uvs.resize(e.count);
  for (size_t i = 0; i < e.count; ++i) {
    float v[9] = {};
    for (size_t k = 0; k < roles.size(); ++k) {
      if (roles[k] == VertexRole::Ignored)
        skip_property(src, e.properties[k], path);
      else
        v[int(roles[k])] = float(src.read(e.properties[k].type));
    }
    for (float x : v)
      if (!std::isfinite(x))
        fail(path, fmt::format("PLY vertex {} has a value that is not a finite number", i));
    mesh->positions[i] = Point3(v[int(VertexRole::X)], v[int(VertexRole::Y)], v[int(VertexRole::Z)]);
    if (normals)
      mesh->normals[i] = Normal3(v[int(VertexRole::NX)], v[int(VertexRole::NY)], v[int(VertexRole::NZ)]);
    if (uvs) mesh->uvs[i] = Point2(v[int(VertexRole::U)], v[int(VertexRole::V)]);
  }
}

template <typename Source>
void read_faces(Source& src, const PlyElement& e, const std::string& path, PlyMesh* mesh) {
  int index_property = -1;
  for (size_t k = 0; k < e.properties.size(); ++k) {
    const PlyProperty& p = e.properties[k];
    if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) index_property = int(k);
  }
  if (index_property < 0) fail(path, "PLY face element has no vertex_indices list");
  mesh->indices.reserve(e.count * 3);
  std::vector<int> polygon;
  for (size_t f = 0; f < e.count; ++f) {
    for (size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (int(k) != index_property) {
        skip_property(src, p, path);
        continue;
      }
      size_t n = read_list_length(src, p, path);
      if (n < 3) fail(path, fmt::format("PLY face {} has {} vertices; at least 3 are needed", f, n));
      polygon.clear();
      for (size_t i = 0; i < n; ++i) {
        double index = src.read(p.type);
        // Written so that NaN fails too.
        if (!(index >= 0 && index < double(mesh->positions.size()) && index == std::floor(index)))
          fail(path, fmt::format("PLY face {} has vertex index {}, not one of the {} vertices' "
                                 "indices", f, index, mesh->positions.size()));
        polygon.push_back(int(index));
      }
      // Triangles stay, quads become two triangles, larger polygons triangle fans.
      for (size_t i = 1; i + 1 < polygon.size(); ++i)
        mesh->indices.insert(mesh->indices.end(), {polygon[0], polygon[i], polygon[i + 1]});
    }
  }
}

template <typename Source>
PlyMesh read_body(Source& src, const PlyHeader& header, const std::string& path) {
  PlyMesh mesh;
  bool has_vertices = false;
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex") {
      read_vertices(src, e, path, &mesh);
      has_vertices = true;
    } else if (e.name == "face") {
      if (!has_vertices) fail(path, "PLY face element comes before the vertex element");
      read_faces(src, e, path, &mesh);
    } else if (!e.properties.empty()) {  // an element without properties has nothing to skip
      for (size_t i = 0; i < e.count; ++i)
        for (const PlyProperty& p : e.properties) skip_property(src, p, path);
    }
  }
  if (!has_vertices) fail(path, "PLY file has no vertex element");
  return mesh;
}

}  // namespace

PlyMesh read_ply(const std::string& path) {
  try {
    return parse_ply(read_file(path), path);
  } catch (const FileReadError& e) {
    fail(path, fmt::format("cannot read PLY file: {}", e.what()));
  }
}

PlyMesh parse_ply(const std::string& data, const std::string& path) {
  PlyHeader header = parse_header(path, data);
  if (header.format == PlyFormat::Ascii) {
    AsciiSource src(path, data, header.data_offset);
    return read_body(src, header, path);
  }
  bool file_little = header.format == PlyFormat::BinaryLittleEndian;
  bool swap = file_little != (std::endian::native == std::endian::little);
  BinarySource src(path, data, header.data_offset, swap);
  return read_body(src, header, path);
}

}  // namespace entropic
