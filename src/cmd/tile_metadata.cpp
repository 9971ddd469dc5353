#include "cmd/tile_metadata.h"

#include <OpenImageIO/hash.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/file_path.h"

namespace entropic {

namespace {

// A file's contents as 32 hex digits (OpenImageIO's FarmHash fingerprint, fixed across
// platforms and versions).
std::string fingerprint(const std::string& bytes) {
  OIIO::farmhash::uint128_t h = OIIO::farmhash::Fingerprint128(bytes.data(), bytes.size());
  return fmt::format("{:016x}{:016x}", OIIO::farmhash::Uint128High64(h),
                     OIIO::farmhash::Uint128Low64(h));
}

// Of the contents, not the paths: a cluster's nodes may mount the scene elsewhere. Sorted, since
// meshes and textures load in parallel.
std::string scene_fingerprint() {
  std::vector<std::string> files;
  for (const std::string& p : input_files()) files.push_back(fingerprint(read_file(p)));
  std::sort(files.begin(), files.end());
  std::string all;
  for (const std::string& f : files) all += f;
  return fingerprint(all);
}

// Exact float text: %a prints every bit, and strtof reads it back to the same float.
std::string exact(float v) { return fmt::format("{:a}", v); }

// "sobol; "integer pixelsamples" [ 16 ]": the plugin and its parameters, leaving out `skip`.
std::string entity_text(const std::string& name, const ParamDict& params,
                        const std::vector<std::string>& skip = {}) {
  const std::string text = canonical_text(params, skip);
  return text.empty() ? name : name + "; " + text;
}

// The importer's options (they shape MGF geometry and its camera), every float exactly.
std::string import_text(const ImportOptions& o) {
  std::string text = fmt::format("strict {} onesided {}", o.strict, o.onesided);
  if (o.look_at) {
    const auto& v = *o.look_at;
    text += fmt::format(" lookat {} {} {} {} {} {} {} {} {}", exact(v.eye.x), exact(v.eye.y),
                        exact(v.eye.z), exact(v.look.x), exact(v.look.y), exact(v.look.z),
                        exact(v.up.x), exact(v.up.y), exact(v.up.z));
  }
  if (o.fov) text += " fov " + exact(*o.fov);
  if (o.curve_divisions) text += fmt::format(" divisions {}", *o.curve_divisions);
  return text;
}

const std::string& key(const TileMetadata& m, const std::string& k, const std::string& path) {
  auto it = m.find(k);
  if (it == m.end())
    throw std::runtime_error(fmt::format("tile part '{}' has no 'entropic:{}' attribute", path, k));
  return it->second;
}

// Whitespace-separated numbers of a key, exactly `count` of them.
template <typename T>
std::vector<T> numbers(const TileMetadata& m, const std::string& k, size_t count,
                       const std::string& path) {
  auto malformed = [&] {
    return std::runtime_error(
        fmt::format("tile part '{}': attribute 'entropic:{}' is malformed", path, k));
  };
  std::istringstream in(key(m, k, path));
  std::vector<T> values;
  std::string word;
  while (in >> word) {
    char* end = nullptr;
    double v = std::strtod(word.c_str(), &end);
    if (*end != '\0') throw malformed();
    values.push_back(T(v));
  }
  if (values.size() != count) throw malformed();
  return values;
}

}  // namespace

std::string bounds_text(const Bounds2i& b) {
  return fmt::format("{} {} {} {}", b.min.x, b.max.x, b.min.y, b.max.y);
}

TileMetadata render_metadata(const SceneDescription& d, const ImportOptions& import,
                             const Film& film) {
  const FilmSettings& s = film.settings();
  TileMetadata m;
  m["scene"] = scene_fingerprint();
  m["camera"] = entity_text(d.camera.name, d.camera.params);
  m["film"] = entity_text(d.film.name, d.film.params, {"filename"});
  m["filter"] = entity_text(d.filter.name, d.filter.params);
  m["sampler"] = entity_text(d.sampler.name, d.sampler.params);
  m["integrator"] = entity_text(d.integrator.name, d.integrator.params);
  m["accelerator"] = entity_text(d.accelerator.name, d.accelerator.params);
  m["options"] = entity_text(d.diffuse_only ? "diffuse-only" : "", d.options);
  m["import"] = import_text(import);
  m["resolution"] = fmt::format("{} {}", s.full_resolution.x, s.full_resolution.y);
  m["pixelbounds"] = bounds_text(s.pixel_bounds);
  m["scale"] = exact(s.scale);
  std::vector<std::string> wb;
  for (float v : s.white_balance.m) wb.push_back(exact(v));
  m["whitebalance"] = fmt::format("{}", fmt::join(wb, " "));
  m["writemaps"] = s.write_maps ? "true" : "false";
  return m;
}

void add_tile_metadata(TileMetadata& m, const TileSpec& tile, const Bounds2i& bounds) {
  m["tile"] = fmt::format("{}/{}", tile.index, tile.count);
  m["tilebounds"] = bounds_text(bounds);
}

bool is_tile_key(const std::string& k) { return k == "tile" || k == "tilebounds"; }

FilmSettings film_settings_from(const TileMetadata& m, const std::string& path) {
  FilmSettings s;
  std::vector<int> res = numbers<int>(m, "resolution", 2, path);
  s.full_resolution = {res[0], res[1]};
  std::vector<int> b = numbers<int>(m, "pixelbounds", 4, path);
  s.pixel_bounds = {{b[0], b[2]}, {b[1], b[3]}};
  s.scale = numbers<float>(m, "scale", 1, path)[0];
  std::vector<float> wb = numbers<float>(m, "whitebalance", 9, path);
  std::copy(wb.begin(), wb.end(), s.white_balance.m.begin());
  s.write_maps = key(m, "writemaps", path) == "true";
  return s;
}

}  // namespace entropic
