#include "mgf/pbrt_writer.h"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/file_path.h"

namespace entropic {

namespace {

std::string quoted(const std::string& s) { return fmt::format("\"{}\"", s); }

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (double d : v) s += fmt::format(" {}", d);
  return s;
}

std::string parameter_text(const Parameter& p) {
  std::string values;
  if (p.type == ParamType::Bool) {
    for (bool b : p.bools) values += b ? " true" : " false";
  } else if (!p.strings.empty()) {
    for (const auto& s : p.strings) values += fmt::format(" {}", quoted(s));
  } else {
    values = numbers(p.numbers);
  }
  return fmt::format("\"{} {}\" [{} ]", param_type_name(p.type), p.name, values);
}

std::string matrix(const std::array<double, 16>& m) {
  return fmt::format("[{} ]", numbers(std::vector<double>(m.begin(), m.end())));
}

// Little-endian bytes of a 4-byte value (x86 and ARM Linux are little-endian already, but the
// file format must not depend on the host).
template <typename T>
void put(std::string& out, T v) {
  static_assert(sizeof(T) == 4);
  unsigned char b[4];
  std::memcpy(b, &v, 4);
  if constexpr (std::endian::native == std::endian::big) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
  out.append(reinterpret_cast<const char*>(b), 4);
}

}  // namespace

PbrtWriter::PbrtWriter(const std::string& path)
    : path_(path), out_(temporary_path(path)), temporary_(temporary_path(path)) {
  if (!out_) throw std::runtime_error(fmt::format("cannot write '{}'", path));
  std::filesystem::path p(path);
  stem_ = p.stem().string();
  directory_ = p.parent_path().string();
  line("# Written by entropic convert");
}

PbrtWriter::~PbrtWriter() {
  out_.close();
  if (temporary_.empty()) return;
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
  for (const std::string& t : ply_temporaries_) std::filesystem::remove(t, ec);
}

std::string PbrtWriter::ply_path(int mesh) const {
  return (std::filesystem::path(directory_) / fmt::format("{}-{}.ply", stem_, mesh)).string();
}

void PbrtWriter::line(const std::string& text) {
  out_ << std::string(size_t(2 * indent_), ' ') << text << '\n';
}

void PbrtWriter::directive(const std::string& head, const ParamDict& params) {
  std::string s = head;
  for (const Parameter& p : params.parameters()) s += "\n    " + parameter_text(p);
  line(s);
}

std::string PbrtWriter::write_ply(const ParamDict& params) {
  const Parameter* P = params.find("P");
  const Parameter* N = params.find("N");
  const Parameter* indices = params.find("indices");
  size_t vertices = P->numbers.size() / 3, faces = indices->numbers.size() / 3;
  std::string file = ply_path(meshes_++);
  std::string header = fmt::format(
      "ply\nformat binary_little_endian 1.0\ncomment written by entropic convert\n"
      "element vertex {}\nproperty float x\nproperty float y\nproperty float z\n{}"
      "element face {}\nproperty list uchar int vertex_indices\nend_header\n",
      vertices, N ? "property float nx\nproperty float ny\nproperty float nz\n" : "", faces);
  std::string body;
  body.reserve(vertices * (N ? 24 : 12) + faces * 13);
  for (size_t i = 0; i < vertices; ++i) {
    for (int c = 0; c < 3; ++c) put(body, float(P->numbers[3 * i + c]));
    if (N)
      for (int c = 0; c < 3; ++c) put(body, float(N->numbers[3 * i + c]));
  }
  for (size_t f = 0; f < faces; ++f) {
    body.push_back(char(3));
    for (int c = 0; c < 3; ++c) put(body, int32_t(indices->numbers[3 * f + c]));
  }
  ply_temporaries_.push_back(temporary_path(file));
  std::ofstream ply(ply_temporaries_.back(), std::ios::binary);
  ply << header << body;
  if (!ply) throw std::runtime_error(fmt::format("cannot write '{}'", file));
  return std::filesystem::path(file).filename().string();
}

void PbrtWriter::camera(const std::string& n, ParamDict p, FileLoc) { directive("Camera " + quoted(n), p); }
void PbrtWriter::sampler(const std::string& n, ParamDict p, FileLoc) { directive("Sampler " + quoted(n), p); }
void PbrtWriter::film(const std::string& n, ParamDict p, FileLoc) { directive("Film " + quoted(n), p); }
void PbrtWriter::integrator(const std::string& n, ParamDict p, FileLoc) { directive("Integrator " + quoted(n), p); }
void PbrtWriter::pixel_filter(const std::string& n, ParamDict p, FileLoc) { directive("PixelFilter " + quoted(n), p); }
void PbrtWriter::accelerator(const std::string& n, ParamDict p, FileLoc) { directive("Accelerator " + quoted(n), p); }
void PbrtWriter::transform_times(double s, double e, FileLoc) { line(fmt::format("TransformTimes {} {}", s, e)); }
void PbrtWriter::color_space(const std::string& n, FileLoc) { line("ColorSpace " + quoted(n)); }
void PbrtWriter::option(Parameter o, FileLoc) { line("Option " + parameter_text(o)); }
void PbrtWriter::world_begin(FileLoc) { line("\nWorldBegin\n"); }
void PbrtWriter::identity(FileLoc) { line("Identity"); }
void PbrtWriter::translate(double x, double y, double z, FileLoc) { line(fmt::format("Translate {} {} {}", x, y, z)); }
void PbrtWriter::scale(double x, double y, double z, FileLoc) { line(fmt::format("Scale {} {} {}", x, y, z)); }
void PbrtWriter::rotate(double d, double x, double y, double z, FileLoc) {
  line(fmt::format("Rotate {} {} {} {}", d, x, y, z));
}
void PbrtWriter::look_at(double ex, double ey, double ez, double lx, double ly, double lz,
                         double ux, double uy, double uz, FileLoc) {
  line(fmt::format("LookAt {} {} {}  {} {} {}  {} {} {}", ex, ey, ez, lx, ly, lz, ux, uy, uz));
}
void PbrtWriter::transform(const std::array<double, 16>& m, FileLoc) { line("Transform " + matrix(m)); }
void PbrtWriter::concat_transform(const std::array<double, 16>& m, FileLoc) { line("ConcatTransform " + matrix(m)); }
void PbrtWriter::coordinate_system(const std::string& n, FileLoc) { line("CoordinateSystem " + quoted(n)); }
void PbrtWriter::coord_sys_transform(const std::string& n, FileLoc) { line("CoordSysTransform " + quoted(n)); }
void PbrtWriter::active_transform(ActiveTransformKind k, FileLoc) {
  line(std::string("ActiveTransform ") +
       (k == ActiveTransformKind::StartTime ? "StartTime" : k == ActiveTransformKind::EndTime ? "EndTime" : "All"));
}
void PbrtWriter::attribute_begin(FileLoc) { line("AttributeBegin"), ++indent_; }
void PbrtWriter::attribute_end(FileLoc) { --indent_, line("AttributeEnd"); }
void PbrtWriter::transform_begin(FileLoc) { line("TransformBegin"), ++indent_; }
void PbrtWriter::transform_end(FileLoc) { --indent_, line("TransformEnd"); }
void PbrtWriter::attribute(const std::string& t, ParamDict p, FileLoc) { directive("Attribute " + quoted(t), p); }
void PbrtWriter::reverse_orientation(FileLoc) { line("ReverseOrientation"); }
void PbrtWriter::material(const std::string& t, ParamDict p, FileLoc) { directive("Material " + quoted(t), p); }
void PbrtWriter::make_named_material(const std::string& n, ParamDict p, FileLoc) {
  directive("MakeNamedMaterial " + quoted(n), p);
}
void PbrtWriter::named_material(const std::string& n, FileLoc) { line("NamedMaterial " + quoted(n)); }
void PbrtWriter::texture(const std::string& n, const std::string& t, const std::string& c,
                         ParamDict p, FileLoc) {
  directive(fmt::format("Texture {} {} {}", quoted(n), quoted(t), quoted(c)), p);
}
void PbrtWriter::make_named_medium(const std::string& n, ParamDict p, FileLoc) {
  directive("MakeNamedMedium " + quoted(n), p);
}
void PbrtWriter::medium_interface(const std::string& i, const std::string& o, FileLoc) {
  line(fmt::format("MediumInterface {} {}", quoted(i), quoted(o)));
}
void PbrtWriter::shape(const std::string& n, ParamDict p, FileLoc loc) {
  // Only plain meshes (positions, optional normals, indices) become PLY files; "onesided",
  // which every shape takes, stays on the plymesh.
  auto in_ply = [](const Parameter& q) {
    return q.name == "P" || q.name == "N" || q.name == "indices";
  };
  bool plain = n == "trianglemesh" && p.find("P") && p.find("indices");
  for (const Parameter& q : p.parameters()) plain &= in_ply(q) || q.name == "onesided";
  if (!plain) return directive("Shape " + quoted(n), p);
  std::vector<Parameter> rest = {
      Parameter{ParamType::String, "filename", {}, {write_ply(p)}, {}, loc, false}};
  for (const Parameter& q : p.parameters())
    if (!in_ply(q)) rest.push_back(q);
  directive("Shape \"plymesh\"", ParamDict(std::move(rest), loc));
}
void PbrtWriter::light_source(const std::string& n, ParamDict p, FileLoc) { directive("LightSource " + quoted(n), p); }
void PbrtWriter::area_light_source(const std::string& n, ParamDict p, FileLoc) {
  directive("AreaLightSource " + quoted(n), p);
}
void PbrtWriter::object_begin(const std::string& n, FileLoc) { line("ObjectBegin " + quoted(n)), ++indent_; }
void PbrtWriter::object_end(FileLoc) { --indent_, line("ObjectEnd"); }
void PbrtWriter::object_instance(const std::string& n, FileLoc) { line("ObjectInstance " + quoted(n)); }
// pbrt-v4 has no directive for it: kept as a comment, for the reader.
void PbrtWriter::group(const std::string& n, FileLoc) { line("# MGF object " + quoted(n)); }
void PbrtWriter::include_file(const std::string& p, FileLoc) { line("# Include " + quoted(p) + " (inlined)"); }
void PbrtWriter::import_begin(const std::string& p, FileLoc) {
  line("# Import " + quoted(p) + " (inlined)");
}
void PbrtWriter::import_end(FileLoc) {}
void PbrtWriter::end_of_files() {
  out_.close();
  if (!out_) throw std::runtime_error(fmt::format("cannot write '{}'", path_));
  // The meshes first, the scene that names them last; then the meshes of an earlier, larger
  // conversion, which nothing names any more.
  namespace fs = std::filesystem;
  auto rename = [](const std::string& from, const std::string& to) {
    std::error_code ec;
    fs::rename(from, to, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot write '{}': {}", to, ec.message()));
  };
  for (size_t n = 0; n < ply_temporaries_.size(); ++n) rename(ply_temporaries_[n], ply_path(int(n)));
  rename(temporary_, path_);
  temporary_.clear();
  std::error_code ec;
  for (int n = meshes_; fs::exists(ply_path(n), ec); ++n) fs::remove(ply_path(n), ec);
}

}  // namespace entropic
