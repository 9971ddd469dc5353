#include "mgf/mgf_reader.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <tuple>

#include "core/file_path.h"
#include "mgf/mgf_lines.h"
#include "mgf/mgf_numbers.h"
#include "mgf/mgf_tessellate.h"
#include "mgf/mgf_transform.h"
#include "mgf/mgf_triangulate.h"

namespace entropic {

size_t MgfScene::triangles() const {
  size_t n = 0;
  for (const auto& m : meshes) n += m.indices.size() / 3;
  return n;
}

namespace {

namespace fs = std::filesystem;

struct MgfVertex {
  Point3 p;
  Normal3 n;  // zero when unset
};

// A named-context kind (colour, material, vertex): a table, an unnamed scratch instance and
// the current one (MGF spec section 2).
template <typename T>
struct Context {
  std::map<std::string, T> named;
  T scratch;
  T* current = &scratch;
  std::string current_name;  // empty for the scratch instance
};

// One open MGF file: its lines, and its name with where it was included from.
struct MgfFile {
  std::shared_ptr<const SourceFile> source;
  fs::path directory;
  std::vector<MgfLine> lines;
};

bool valid_name(const std::string& s) {
  size_t i = !s.empty() && s[0] == '_' ? 1 : 0;
  if (i >= s.size() || !std::isalpha((unsigned char)s[i])) return false;
  for (char c : s)
    if (c < 33 || c > 126) return false;
  return true;
}

class Reader {
 public:
  explicit Reader(const MgfOptions& options) : options_(options) {
    if (options.divisions < 1 || options.divisions > kMaxMgfDivisions)
      throw_error(FileLoc{}, "MGF divisions must be from 1 to {}, got {}", kMaxMgfDivisions,
                  options.divisions);
    transforms_.push_back(Transform());
  }

  void run_file(const std::string& path, const FileLoc& requested_at);
  void run_text(const std::string& text, const std::string& filename);
  // The scene, after the one warning about unknown entities.
  MgfScene take();

 private:
  void run(const MgfFile& file);
  void run_lines(const MgfFile& file, size_t begin, size_t end);
  // Returns the index of the last line it consumed.
  size_t entity(const MgfFile& file, size_t index, size_t end);

  FileLoc loc(const MgfFile& f, const MgfLine& l) const { return FileLoc{f.source, l.number, 0}; }
  // A file name in `f` (an `i` or `ies` argument): relative names are in f's folder.
  static std::string relative_to(const MgfFile& f, const std::string& name) {
    fs::path p(name);
    return (p.is_absolute() ? p : f.directory / p).lexically_normal().string();
  }
  static void count(const MgfLine& l, size_t min, size_t max, const FileLoc& at);
  double real(const MgfLine& l, size_t i, const FileLoc& at) const {
    return parse_mgf_real(l.words[i], l.words[0].c_str(), at);
  }
  Point3 point(const MgfLine& l, size_t i, const FileLoc& at) const {
    return Point3(float(real(l, i, at)), float(real(l, i + 1, at)), float(real(l, i + 2, at)));
  }
  const MgfVertex& vertex(const std::string& name, const FileLoc& at) const;

  template <typename T>
  void context(Context<T>& c, const MgfLine& l, const FileLoc& at, const char* kind);
  void xf_block(const MgfFile& file, size_t index, size_t end, size_t* last);
  // Counts the instances `spec` is about to make against options_.max_array_instances.
  void add_instances(const MgfTransformSpec& spec, const char* entity, const FileLoc& at);
  void include(const MgfFile& file, const MgfLine& l, const FileLoc& at);
  void color_entity(const MgfLine& l, const FileLoc& at);
  void material_entity(const MgfLine& l, const FileLoc& at);
  void face(const MgfLine& l, const FileLoc& at);
  void face_with_holes(const MgfLine& l, const FileLoc& at);
  void primitive(const MgfLine& l, const FileLoc& at);

  // Adds triangles given in the current coordinates (before xf) with the current material.
  void add(const TriangleSoup& soup, const FileLoc& at);
  int material_index(const FileLoc& at);

  const MgfOptions& options_;
  MgfScene scene_;
  Context<MgfColor> colors_;
  Context<MgfMaterial> materials_;
  Context<MgfVertex> vertices_;
  std::vector<Transform> transforms_;  // composed: back() maps to MGF world
  std::vector<std::string> objects_;
  std::vector<fs::path> open_files_;
  std::map<std::tuple<int, bool, std::string>, size_t> mesh_of_;  // (material, smooth, object)
  int last_material_ = -1;
  double array_instances_ = 0;  // made so far, for options_.max_array_instances
  size_t unknown_entities_ = 0;  // lines ignored, the first of them at first_unknown_
  FileLoc first_unknown_;
  std::string first_unknown_word_;
  size_t out_of_gamut_ = 0;  // materials with a colour scaled into the gamut, the first here:
  FileLoc first_out_of_gamut_;
  std::string first_out_of_gamut_name_;
};

MgfScene Reader::take() {
  if (unknown_entities_ > 0)
    warn(first_unknown_, "unknown MGF entity '{}' ignored; {} line{} with unknown entities in "
                         "all (--mgf-strict makes them errors)",
         first_unknown_word_, unknown_entities_, unknown_entities_ == 1 ? "" : "s");
  if (out_of_gamut_ > 0)
    warn(first_out_of_gamut_, "MGF material {} has a colour outside the sRGB gamut; {} material{} "
                              "in all scaled down (hue kept) to reflect at most 1",
         first_out_of_gamut_name_, out_of_gamut_, out_of_gamut_ == 1 ? "" : "s");
  return std::move(scene_);
}

void Reader::count(const MgfLine& l, size_t min, size_t max, const FileLoc& at) {
  size_t n = l.words.size() - 1;
  if (n >= min && n <= max) return;
  const std::string& k = l.words[0];
  if (min == max) throw_error(at, "'{}' needs {} argument{}, found {}", k, min, min == 1 ? "" : "s", n);
  if (n < min) throw_error(at, "'{}' needs at least {} arguments, found {}", k, min, n);
  throw_error(at, "'{}' takes at most {} arguments, found {}", k, max, n);
}

const MgfVertex& Reader::vertex(const std::string& name, const FileLoc& at) const {
  auto it = vertices_.named.find(name);
  if (it == vertices_.named.end()) throw_error(at, "undefined vertex '{}'", name);
  return it->second;
}

void Reader::run_file(const std::string& path, const FileLoc& requested_at) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(path, ec);
  if (ec) canonical = path;
  for (const auto& open : open_files_)
    if (open == canonical) throw_error(requested_at, "include cycle: '{}' is already being read", path);
  std::string text;
  try {
    text = read_file(path);
  } catch (const FileReadError& e) {
    throw_error(requested_at, "cannot read MGF file '{}': {}", path, e.what());
  }
  MgfFile file{source_file(path, requested_at), fs::path(path).parent_path(),
               split_mgf_lines(text)};
  open_files_.push_back(canonical);
  run(file);
  open_files_.pop_back();
}

void Reader::run_text(const std::string& text, const std::string& filename) {
  MgfFile file{source_file(filename), fs::path(filename).parent_path(), split_mgf_lines(text)};
  run(file);
}

void Reader::run(const MgfFile& file) {
  size_t depth = transforms_.size(), objects = objects_.size();
  run_lines(file, 0, file.lines.size());
  FileLoc end{file.source, file.lines.empty() ? 0 : file.lines.back().number, 0};
  if (transforms_.size() != depth)
    throw_error(end, "'xf' not ended: the file ends with {} transform(s) open",
                transforms_.size() - depth);
  // Objects only name geometry, so an open one loses nothing: the reference parser accepts
  // it, but a missing 'o' usually means a missing line.
  if (objects_.size() > objects) {
    warn(end, "'o' not ended: the file ends with object '{}' open", objects_.back());
    objects_.resize(objects);
  }
}

void Reader::run_lines(const MgfFile& file, size_t begin, size_t end) {
  size_t depth = transforms_.size();
  for (size_t i = begin; i < end; ++i) {
    i = entity(file, i, end);
    if (transforms_.size() < depth) {  // a bare xf ended a transform begun outside
      const MgfLine& l = file.lines[i];
      throw_error(loc(file, l), "'xf': no transform to end");
    }
  }
}

template <typename T>
void Reader::context(Context<T>& c, const MgfLine& l, const FileLoc& at, const char* kind) {
  count(l, 0, 3, at);
  const auto& w = l.words;
  if (w.size() == 1) {
    c.scratch = T{};
    c.current = &c.scratch;
    c.current_name.clear();
    return;
  }
  if (!valid_name(w[1])) throw_error(at, "'{}': illegal name '{}'", w[0], printable_word(w[1]));
  if (w.size() == 2) {
    auto it = c.named.find(w[1]);
    if (it == c.named.end()) throw_error(at, "undefined {} '{}'", kind, w[1]);
    c.current = &it->second;
    c.current_name = w[1];
    return;
  }
  if (w[2] != "=") throw_error(at, "'{}': expected '=' after the name, found '{}'", w[0], w[2]);
  T value{};
  if (w.size() == 4) {
    auto it = c.named.find(w[3]);
    if (it == c.named.end()) throw_error(at, "undefined {} '{}'", kind, w[3]);
    value = it->second;
  }
  T& slot = c.named[w[1]];
  slot = value;
  c.current = &slot;
  c.current_name = w[1];
}

size_t Reader::entity(const MgfFile& file, size_t index, size_t end) {
  const MgfLine& l = file.lines[index];
  const std::string& k = l.words[0];
  FileLoc at = loc(file, l);
  if (k[0] == '#') return index;  // '#' comments, and the common '#text' as one too
  ++scene_.entities;
  if (k == "xf") {
    if (l.words.size() == 1) {
      if (transforms_.size() <= 1) throw_error(at, "'xf': no transform to end");
      transforms_.pop_back();
      return index;
    }
    size_t last = index;
    xf_block(file, index, end, &last);
    return last;
  }
  if (k == "o") {
    count(l, 0, 1, at);
    if (l.words.size() == 1) {
      if (objects_.empty()) throw_error(at, "'o': no object to end");
      objects_.pop_back();
    } else {
      objects_.push_back(l.words[1]);
    }
  } else if (k == "i") {
    include(file, l, at);
  } else if (k == "ies") {
    count(l, 1, size_t(-1), at);
    size_t first = 2;
    if (l.words.size() > 3 && l.words[2] == "-m") real(l, 3, at), first = 4;
    parse_mgf_transform(std::span(l.words).subspan(first), at);
    // The error_code form: a name the file system cannot take (too long, say) is a missing
    // file, not a std::filesystem exception.
    std::error_code ec;
    if (!fs::is_regular_file(relative_to(file, l.words[1]), ec))
      throw_error(at, "'ies': cannot open IES file '{}'", relative_to(file, l.words[1]));
    warn(at, "'ies': IES luminaire '{}' is not rendered", l.words[1]);
  } else if (k == "c") {
    context(colors_, l, at, "colour");
  } else if (k == "m") {
    context(materials_, l, at, "material");
  } else if (k == "v") {
    context(vertices_, l, at, "vertex");
  } else if (k == "p") {
    count(l, 3, 3, at);
    vertices_.current->p = point(l, 1, at);
  } else if (k == "n") {
    count(l, 3, 3, at);
    Vec3 n = point(l, 1, at);
    vertices_.current->n = length_squared(n) > 0 ? normalize(n) : Vec3();
  } else if (k == "cxy" || k == "cspec" || k == "cct" || k == "cmix") {
    color_entity(l, at);
  } else if (k == "sides" || k == "rd" || k == "td" || k == "ed" || k == "rs" || k == "ts" ||
             k == "ir") {
    material_entity(l, at);
  } else if (k == "f") {
    face(l, at);
  } else if (k == "fh") {
    face_with_holes(l, at);
  } else if (k == "sph" || k == "cyl" || k == "cone" || k == "prism" || k == "ring" ||
             k == "torus") {
    primitive(l, at);
  } else if (options_.strict) {
    throw_error(at, "unknown MGF entity '{}'", printable_word(k));
  } else if (unknown_entities_++ == 0) {
    first_unknown_ = at;
    first_unknown_word_ = printable_word(k);
  }
  return index;
}

// `xf` with arguments: without arrays it begins a transform that a later bare `xf` ends;
// with -a arrays the body up to the matching bare `xf` (in this file) runs once per instance.
void Reader::xf_block(const MgfFile& file, size_t index, size_t end, size_t* last) {
  const MgfLine& l = file.lines[index];
  FileLoc at = loc(file, l);
  MgfTransformSpec spec = parse_mgf_transform(std::span(l.words).subspan(1), at);
  if (!spec.has_arrays()) {
    transforms_.push_back(transforms_.back() * MgfInstances(spec).transform());
    *last = index;
    return;
  }
  size_t close = index + 1;
  for (int depth = 0; close < end; ++close) {
    const auto& w = file.lines[close].words;
    if (w[0] != "xf") continue;
    if (w.size() > 1) ++depth;
    else if (depth-- == 0) break;
  }
  if (close >= end) throw_error(at, "'xf': the array's body is not ended by a bare 'xf' in this file");
  add_instances(spec, "xf", at);
  for (MgfInstances instance(spec); !instance.done(); instance.next()) {
    size_t depth = transforms_.size();
    transforms_.push_back(transforms_.back() * instance.transform());
    run_lines(file, index + 1, close);
    if (transforms_.size() != depth + 1)
      throw_error(at, "'xf': a transform begun inside the array's body is not ended in it");
    transforms_.pop_back();
  }
  *last = close;
}

void Reader::add_instances(const MgfTransformSpec& spec, const char* entity, const FileLoc& at) {
  if (!spec.has_arrays()) return;
  double n = spec.instance_count();
  if (array_instances_ + n > options_.max_array_instances)
    throw_error(at, "'{}': {} array instances{} exceed the limit of {} per MGF scene", entity,
                n, array_instances_ > 0 ? fmt::format(" after {} others", array_instances_) : "",
                options_.max_array_instances);
  array_instances_ += n;
}

void Reader::include(const MgfFile& file, const MgfLine& l, const FileLoc& at) {
  count(l, 1, size_t(-1), at);
  std::string path = relative_to(file, l.words[1]);
  MgfTransformSpec spec = parse_mgf_transform(std::span(l.words).subspan(2), at);
  add_instances(spec, "i", at);
  for (MgfInstances instance(spec); !instance.done(); instance.next()) {
    transforms_.push_back(transforms_.back() * instance.transform());
    run_file(path, at);
    transforms_.pop_back();
  }
}

void Reader::color_entity(const MgfLine& l, const FileLoc& at) {
  const std::string& k = l.words[0];
  MgfColor& c = *colors_.current;
  if (k == "cxy") {
    count(l, 2, 2, at);
    double x = real(l, 1, at), y = real(l, 2, at);
    if (x >= 0 && y > 0 && x + y <= 1) {
      c = mgf_color_from_xy(x, y);
      return;
    }
    std::string problem =
        fmt::format("'cxy': chromaticity ({}, {}) needs x >= 0, y > 0 and x + y <= 1", x, y);
    if (options_.strict) throw SceneError(at, problem);
    warn(at, "{}; black is used, as RenderPark does", problem);
    c = MgfColor{0, 0, 0};
  } else if (k == "cspec") {
    count(l, 4, size_t(-1), at);
    double lo = real(l, 1, at), hi = real(l, 2, at);
    if (!(hi > lo)) throw_error(at, "'cspec': the wavelength range {} to {} is empty", lo, hi);
    std::vector<double> values;
    for (size_t i = 3; i < l.words.size(); ++i) values.push_back(real(l, i, at));
    if (!mgf_color_from_spectrum(lo, hi, values, &c))
      throw_error(at, "'cspec': the spectrum has no luminance");
  } else if (k == "cct") {
    count(l, 1, 1, at);
    double t = real(l, 1, at);
    if (t < 1000) throw_error(at, "'cct': temperature {} K is below 1000 K", t);
    c = mgf_color_from_temperature(t);
  } else {  // cmix
    if (l.words.size() < 5 || l.words.size() % 2 == 0)
      throw_error(at, "'cmix' needs weight-colour pairs (at least 2), found {} arguments",
                  l.words.size() - 1);
    std::vector<double> weights;
    std::vector<MgfColor> colors;
    double sum = 0;
    for (size_t i = 1; i < l.words.size(); i += 2) {
      weights.push_back(real(l, i, at));
      sum += weights.back();
      auto it = colors_.named.find(l.words[i + 1]);
      if (it == colors_.named.end()) throw_error(at, "undefined colour '{}'", l.words[i + 1]);
      colors.push_back(it->second);
    }
    if (!(sum > 0)) throw_error(at, "'cmix': the weights must sum to more than 0");
    c = mgf_color_mix(weights, colors);
  }
}

void Reader::material_entity(const MgfLine& l, const FileLoc& at) {
  const std::string& k = l.words[0];
  MgfMaterial& m = *materials_.current;
  auto unit = [&](size_t i) {
    double v = real(l, i, at);
    if (v < 0 || v > 1) throw_error(at, "'{}': {} is outside [0, 1]", k, v);
    return v;
  };
  auto slope = [&](size_t i) {
    double v = real(l, i, at);
    if (v < 0) throw_error(at, "'{}': roughness {} is negative", k, v);
    return v;
  };
  if (k == "sides") {
    count(l, 1, 1, at);
    int s = parse_mgf_integer(l.words[1], "sides", at);
    if (s != 1 && s != 2) throw_error(at, "'sides' must be 1 or 2, found {}", s);
    m.sides = s;
  } else if (k == "rd") {
    count(l, 1, 1, at);
    m.rd = unit(1), m.rd_color = *colors_.current;
  } else if (k == "td") {
    count(l, 1, 1, at);
    m.td = unit(1), m.td_color = *colors_.current;
  } else if (k == "ed") {
    count(l, 1, 1, at);
    m.ed = real(l, 1, at);
    if (m.ed < 0) throw_error(at, "'ed': emittance {} is negative", m.ed);
    m.ed_color = *colors_.current;
  } else if (k == "rs") {
    count(l, 2, 2, at);
    m.rs = unit(1), m.rs_alpha = slope(2), m.rs_color = *colors_.current;
  } else if (k == "ts") {
    count(l, 2, 2, at);
    m.ts = unit(1), m.ts_alpha = slope(2), m.ts_color = *colors_.current;
  } else {  // ir
    count(l, 2, 2, at);
    double nr = real(l, 1, at), ni = real(l, 2, at);
    if (nr <= 1e-6) throw_error(at, "'ir': the real index {} must be positive", nr);
    m.nr = nr, m.ni = ni;
  }
}

int Reader::material_index(const FileLoc& at) {
  const MgfMaterial& m = *materials_.current;
  if (last_material_ >= 0 && scene_.materials[size_t(last_material_)] == m) return last_material_;
  for (size_t i = 0; i < scene_.materials.size(); ++i)
    if (scene_.materials[i] == m) return last_material_ = int(i);
  scene_.materials.push_back(m);
  MappedMaterial mapped = map_mgf_material(m, "", at);
  std::string name = materials_.current_name.empty() ? "(unnamed)" : "'" + materials_.current_name + "'";
  if (!mapped.notes.empty()) {
    std::string text;
    for (const std::string& n : mapped.notes) text += (text.empty() ? "" : "; ") + n;
    warn(at, "MGF material {} approximated: {}", name, text);
  }
  if (mapped.out_of_gamut && out_of_gamut_++ == 0) first_out_of_gamut_ = at, first_out_of_gamut_name_ = name;
  return last_material_ = int(scene_.materials.size() - 1);
}

void Reader::add(const TriangleSoup& soup, const FileLoc& at) {
  if (soup.triangles.empty()) return;
  const Transform& t = transforms_.back();
  bool flip = t.swaps_handedness();
  bool smooth = !soup.n.empty();
  int material = material_index(at);
  std::string object = fmt::format("{}", fmt::join(objects_, "/"));
  auto [it, fresh] = mesh_of_.try_emplace({material, smooth, object}, scene_.meshes.size());
  if (fresh) {
    MgfMesh mesh;
    mesh.material = material;
    mesh.smooth = smooth;
    mesh.object = std::move(object);
    mesh.loc = at;
    scene_.meshes.push_back(std::move(mesh));
  }
  MgfMesh& mesh = scene_.meshes[it->second];
  int base = int(mesh.p.size());
  for (const Point3& p : soup.p) {
    mesh.p.push_back(t.point(p));
    scene_.bounds.expand(mesh.p.back());
  }
  for (const Normal3& n : soup.n) {
    Vec3 v = t.vector(n);
    mesh.n.push_back(length_squared(v) > 0 ? normalize(v) : v);
  }
  for (const auto& tri : soup.triangles) {
    mesh.indices.push_back(base + tri[0]);
    mesh.indices.push_back(base + (flip ? tri[2] : tri[1]));
    mesh.indices.push_back(base + (flip ? tri[1] : tri[2]));
  }
}

void Reader::face(const MgfLine& l, const FileLoc& at) {
  count(l, 3, size_t(-1), at);
  TriangleSoup soup;
  bool normals = true;
  for (size_t i = 1; i < l.words.size(); ++i) {
    const MgfVertex& v = vertex(l.words[i], at);
    soup.p.push_back(v.p);
    soup.n.push_back(v.n);
    normals &= length_squared(v.n) > 0;
  }
  if (!normals) soup.n.clear();
  std::vector<int> loop(soup.p.size());
  for (size_t i = 0; i < loop.size(); ++i) loop[i] = int(i);
  soup.triangles = triangulate_polygon(soup.p, loop);
  if (soup.triangles.empty()) warn(at, "'f': degenerate face (no area) skipped");
  add(soup, at);
}

void Reader::face_with_holes(const MgfLine& l, const FileLoc& at) {
  count(l, 3, size_t(-1), at);
  TriangleSoup soup;
  std::vector<std::vector<int>> contours(1);
  for (size_t i = 1; i < l.words.size(); ++i) {
    if (l.words[i] == "-") {
      contours.emplace_back();
      continue;
    }
    soup.p.push_back(vertex(l.words[i], at).p);
    contours.back().push_back(int(soup.p.size() - 1));
  }
  if (contours.back().empty()) contours.pop_back();  // a trailing '-'
  for (const auto& c : contours)
    if (c.size() < 3) throw_error(at, "'fh': every contour needs at least 3 vertices");
  soup.triangles =
      triangulate_with_holes(soup.p, contours[0], std::span(contours).subspan(1));
  if (soup.triangles.empty()) warn(at, "'fh': degenerate face (no area) skipped");
  add(soup, at);
}

void Reader::primitive(const MgfLine& l, const FileLoc& at) {
  const std::string& k = l.words[0];
  int n = options_.divisions;
  auto radius = [&](size_t i) {
    double r = real(l, i, at);
    if (r == 0) throw_error(at, "'{}': the radius must not be 0", k);
    return r;
  };
  if (k == "sph") {
    count(l, 2, 2, at);
    add(tessellate_sphere(vertex(l.words[1], at).p, radius(2), n), at);
  } else if (k == "cyl" || k == "cone") {
    bool cyl = k == "cyl";
    count(l, cyl ? 3 : 4, cyl ? 3 : 4, at);
    Point3 p1 = vertex(l.words[1], at).p, p2 = vertex(l.words[3], at).p;
    double r1 = cyl ? radius(2) : real(l, 2, at), r2 = cyl ? r1 : real(l, 4, at);
    if (r1 == 0 && r2 == 0) throw_error(at, "'cone': both radii are 0");
    if ((r1 < 0 && r2 > 0) || (r1 > 0 && r2 < 0)) throw_error(at, "'cone': radii of mixed signs");
    if (p1 == p2) throw_error(at, "'{}': the two end vertices coincide", k);
    add(tessellate_cone(p1, r1, p2, r2, n), at);
  } else if (k == "ring" || k == "torus") {
    count(l, 3, 3, at);
    const MgfVertex& c = vertex(l.words[1], at);
    if (length_squared(c.n) == 0) throw_error(at, "'{}': centre vertex '{}' has no normal", k, l.words[1]);
    double rmin = real(l, 2, at), rmax = real(l, 3, at);
    if (k == "ring") {
      if (!(rmin >= 0 && rmin < rmax)) throw_error(at, "'ring' needs 0 <= rmin < rmax");
      add(tessellate_ring(c.p, c.n, rmin, rmax, n), at);
    } else {
      if ((rmin < 0) != (rmax < 0) && rmin != 0) throw_error(at, "'torus': radii of mixed signs");
      if (!(std::abs(rmax) > std::abs(rmin))) throw_error(at, "'torus' needs |rmax| > |rmin|");
      add(tessellate_torus(c.p, c.n, rmin, rmax, n), at);
    }
  } else {  // prism
    count(l, 4, size_t(-1), at);
    std::vector<Point3> polygon;
    std::vector<int> loop;
    for (size_t i = 1; i + 1 < l.words.size(); ++i) {
      polygon.push_back(vertex(l.words[i], at).p);
      loop.push_back(int(i - 1));
    }
    double len = real(l, l.words.size() - 1, at);
    if (std::abs(len) <= 1e-6) throw_error(at, "'prism': the length must not be 0");
    Vec3 normal = polygon_normal(polygon, loop);
    if (length_squared(normal) == 0) throw_error(at, "'prism': the polygon has no area");
    add(tessellate_prism(polygon, normalize(normal), len), at);
  }
}

}  // namespace

MgfScene read_mgf_file(const std::string& path, const FileLoc& requested_at,
                       const MgfOptions& options) {
  Reader reader(options);
  reader.run_file(path, requested_at);
  return reader.take();
}

MgfScene read_mgf_string(const std::string& text, const std::string& filename,
                         const MgfOptions& options) {
  Reader reader(options);
  reader.run_text(text, filename);
  return reader.take();
}

}  // namespace entropic
