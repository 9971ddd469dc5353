#include "cmd/complexity_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "builder/build.h"
#include "cmd/import_options.h"
#include "complexity/cells.h"
#include "complexity/animation.h"
#include "complexity/complexity_json.h"
#include "complexity/field_grid.h"
#include "complexity/field_maps.h"
#include "complexity/patch_crossings.h"
#include "complexity/point_complexity.h"
#include "complexity/region.h"
#include "complexity/scene_complexity.h"
#include "complexity/spatial_complexity.h"
#include "core/error.h"
#include "core/file_path.h"
#include "core/progress.h"
#include "image/image.h"
#include "parser/scene_builder.h"
#include "radiosity/patches.h"

namespace entropic {

namespace {

// The measures assume a closed scene; above this share of escaping line ends (0.1%) a warning
// says they describe something else, and --strict refuses.
constexpr double kEscapeBound = 1e-3;

struct ComplexityArgs {
  std::string scene, json_file;
  uint64_t lines = 1'000'000;
  int subdivide = 0, divisions = 8;
  uint64_t seed = 0;
  std::vector<float> point;  // x y z, or empty
  std::vector<std::string> animation;  // frame files, or empty
  std::optional<uint64_t> rays;  // default: 10^5 at a --point, 10^4 a grid point
  std::string slice, maps_prefix = "complexity", region;
  int grid = 64;
  int spatial = 0;         // grid points a side for C_r, or 0
  std::vector<float> box;  // x0 y0 z0 x1 y1 z1, or empty: the scene's bounds
  bool strict = false, quiet = false;
  std::optional<int> nthreads;
  ImportOptions import;
};

void print_measures(const ComplexityArgs& args, const SceneComplexity& s) {
  const ChannelMeasures& m = s.channel;
  fmt::print("scene              {}\n", args.scene);
  fmt::print("cells              {} ({}), A_T = {:.6g}\n", s.cells,
             args.subdivide == 0 ? std::string("the scene's patches")
                                 : fmt::format("patches split {} times into four", args.subdivide),
             s.area);
  fmt::print("lines              {} global lines, {} met the scene, {} segments\n", s.lines,
             s.lines_hit, s.segments);
  fmt::print("HP   (eq. 2.85)    {:.4f} bits  positional entropy\n", m.HP);
  fmt::print("HS   (eq. 2.87)    {:.4f} bits  scene entropy\n", m.HS);
  fmt::print("HJ   (eq. 2.88)    {:.4f} bits  joint entropy\n", m.HJ);
  fmt::print("IS   (eq. 2.89)    {:.4f} bits  discrete mutual information\n", m.IS);
  fmt::print("     sampling bias {:.4f} bits  of IS, from the number of lines (Miller-Madow)\n",
             s.is_sampling_bias);
  fmt::print("IcS  (eq. 2.91)    {:.4f} bits  continuous mutual information\n", s.ic_s);
  fmt::print("delta = IcS - IS   {:.4f} bits  discretisation error (eq. 2.92)\n",
             s.discretisation_error);
  if (std::isnan(s.relative_accuracy))
    fmt::print("IS / IcS           n/a (IcS = 0)\n");
  else
    fmt::print("IS / IcS           {:.4f}  relative discretisation accuracy\n", s.relative_accuracy);
  fmt::print("escaped line ends  {:.4f}%\n", 100 * s.escaped_share);
}

void print_point(const PointMeasurement& m) {
  const PointComplexity& p = m.measures;
  fmt::print("point              ({:g}, {:g}, {:g}), {} directions, {} lost\n", m.x.x, m.x.y,
             m.x.z, p.rays, p.lost);
  fmt::print("Hp   (eq. 3.6)     {:.4f} bits  entropy field\n", p.entropy);
  fmt::print("Ip   (eq. 3.8)     {:.4f} bits  mutual information field\n", p.information);
  fmt::print("Hc   (eq. 3.16)    {:.4f} bits  cross-entropy field\n", p.cross_entropy);
  fmt::print("Icp  (eq. 3.12)    {:.4f} bits  point complexity = distance {:.4f} + orientation {:.4f}\n",
             p.continuous, p.distance, p.orientation);
}

// The scene's camera, for view-plane slices.
struct ViewingCamera {
  std::shared_ptr<const Camera> camera;
  Point2i film_resolution;
};

// A view-plane slice has --grid points along the film's longer side, as many as its aspect
// gives along the other.
SliceMeasurement measure_slice(const ComplexityArgs& args, const FileLoc& loc, Slice slice,
                               const PatchScene& patches, const ElementTree& cells,
                               const CellShares& shares, const ViewingCamera& camera) {
  std::vector<Point3> points;
  if (slice.view_plane) {
    Point2i res = camera.film_resolution;
    int longer = std::max(res.x, res.y);
    auto side = [&](int n) { return std::max(2, int(std::lround(double(args.grid) * n / longer))); };
    slice.width = side(res.x);
    slice.height = side(res.y);
    try {
      points = view_plane_points(slice, *camera.camera, res);
    } catch (const std::invalid_argument& e) {
      throw_error(loc, "--slice {}: {}", slice.name(), e.what());
    }
  } else {
    points = slice_points(slice, patches.bounds());
  }
  SliceMeasurement m;
  m.slice = slice;
  m.rays = args.rays.value_or(10'000);
  ProgressReporter progress((long long)slice.width * slice.height, "field maps", args.quiet);
  FieldGrid grid =
      field_grid(patches, cells, shares, slice, std::move(points), m.rays, args.seed, &progress);
  progress.done();
  m.ranges = write_field_maps(grid, args.maps_prefix, std::max(1, 256 / slice.width));
  m.files = field_map_files(args.maps_prefix);
  fmt::print("field maps         {}, {}x{} points, {} directions each -> {}.*\n", slice.name(),
             slice.width, slice.height, m.rays, args.maps_prefix);
  for (const FieldRange& r : m.ranges)
    fmt::print("  {:<16} [{:.3f}, {:.3f}]\n", r.name, r.min, r.max);
  return m;
}

SpatialComplexity measure_spatial(const ComplexityArgs& args, const FileLoc& loc,
                                  const PatchScene& patches, const ElementTree& cells,
                                  const CellShares& shares) {
  Bounds3 box = patches.bounds();
  if (!args.box.empty())
    box = Bounds3{{args.box[0], args.box[1], args.box[2]}, {args.box[3], args.box[4], args.box[5]}};
  uint64_t rays = args.rays.value_or(10'000);
  ProgressReporter progress((long long)args.spatial * args.spatial * args.spatial,
                            "spatial complexity", args.quiet);
  SpatialComplexity c =
      spatial_complexity(patches, cells, shares, box, args.spatial, rays, args.seed, &progress);
  progress.done();
  if (c.points == 0)
    throw_error(loc, "--spatial: none of the {}^3 grid points in the box is in the scene's "
                "free space (each is inside a closed object or outside the enclosure)", args.spatial);
  fmt::print("Cr   (eq. 3.47)    {:.4f} bits  spatial complexity, mean Icp over {} points "
             "({}^3 in [{:g} {:g} {:g}]-[{:g} {:g} {:g}], {} outside the free space left out), "
             "{} directions each; Icp in [{:.4f}, {:.4f}]\n",
             c.complexity, c.points, c.grid, box.min.x, box.min.y, box.min.z, box.max.x,
             box.max.y, box.max.z, c.outside, rays, c.min, c.max);
  return c;
}

// One scene's patches, cells and global lines.
struct Measured {
  std::string path;
  FileLoc loc;
  std::unique_ptr<PatchScene> patches;
  std::unique_ptr<ElementTree> cells;  // points into *patches
  GlobalLineCounts counts;
  SceneComplexity s;
  double seconds = 0;  // casting the lines
  ViewingCamera camera;
};

// The surfaces (cells) of the region: those meshed from the ObjectInstance(s) or the MGF
// object named `name`.
// Checked before any line is cast.
std::vector<bool> region_cells(const Measured& m, const std::string& name);

// `check` sees the scene's cells before the lines are cast (and may refuse them).
Measured measure_scene(const ComplexityArgs& args, const std::string& path, const char* title,
                       const std::function<void(const Measured&)>& check = {}) {
  Measured m;
  m.path = path;
  m.loc = FileLoc{source_file(path)};
  {
    BuiltScene built = build_scene(read_scene_file(path, args.import));
    PatchOptions patch_options;
    patch_options.divisions = args.divisions;
    patch_options.all_two_sided = true;
    patch_options.material_warnings = false;  // the measures are purely geometric
    m.patches = std::make_unique<PatchScene>(built.scene, patch_options);
    m.camera = {built.scene.camera, built.scene.film->full_resolution()};
  }
  if (m.patches->patches().empty())
    throw_error(m.loc, "the scene has no surfaces: scene complexity needs geometry");
  m.cells = std::make_unique<ElementTree>(uniform_cells(m.patches->patches(), args.subdivide));
  if (check) check(m);

  PatchCrossings crossings(m.patches->patches());  // an Embree scene, built before the timing
  auto t0 = std::chrono::steady_clock::now();
  ProgressReporter progress((long long)args.lines, title, args.quiet);
  m.counts = cast_global_lines(crossings, m.patches->bounds(), *m.cells, {args.lines, args.seed},
                               &progress);
  progress.done();
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    m.s = scene_complexity(*m.cells, m.counts);
  } catch (const std::runtime_error& e) {
    throw_error(m.loc, "{}", e.what());
  }
  if (m.s.escaped_share > kEscapeBound) {
    std::string why = fmt::format(
        "{:.3f}% of the line ends on the scene's surfaces escape (bound {:g}%): the scene is "
        "not closed, and the measures assume it is",
        100 * m.s.escaped_share, 100 * kEscapeBound);
    if (args.strict) throw_error(m.loc, "{} (--strict)", why);
    warning(m.loc, why);
  }
  // The bias is first-order: beyond a tenth of IS it is no longer a small correction.
  if (m.s.is_sampling_bias > 0.1 * std::max(m.s.channel.IS, 1e-3))
    warning(m.loc, fmt::format("IS is biased upwards by about {:.3g} bits: {} cells need more "
                               "than {} lines (raise --lines or lower --subdivide)",
                               m.s.is_sampling_bias, m.s.cells, m.s.lines));
  return m;
}

void print_summary(uint64_t lines, uint64_t segments, size_t cells, double seconds,
                   const std::string& json_file) {
  fmt::print(stderr,
             "entropic complexity: {} lines, {} segments, {} cells in {:.2f} s: {}lines/s, "
             "{}segments/s{}\n",
             lines, segments, cells, seconds, si_rate(double(lines) / seconds),
             si_rate(double(segments) / seconds), json_file.empty() ? "" : " -> " + json_file);
}

std::vector<bool> region_cells(const Measured& m, const std::string& name) {
  std::vector<bool> in(m.cells->size(), false);
  std::set<std::string> names;
  bool any = false;
  for (size_t c = 0; c < m.cells->size(); ++c) {
    const std::string& group = m.patches->group((*m.cells)[int(c)].patch);
    if (!group.empty()) names.insert(group);
    // MGF objects nest as "outer/inner": a region is an object with everything inside it.
    bool inside = group == name || group.starts_with(name + "/");
    in[c] = (*m.cells)[int(c)].is_leaf() && inside;
    any = any || in[c];
  }
  if (!any)
    throw_error(m.loc, "--region: no surface belongs to an ObjectInstance or MGF object named "
                "'{}'; the scene has: {}", name,
                names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", ")));
  return in;
}

RegionMeasurement measure_region(const Measured& m, const std::string& name,
                                 const CellShares& shares) {
  RegionMeasurement r{name, region_complexity(m.counts, region_cells(m, name), shares.a,
                                              shares.total_area)};
  const RegionComplexity& c = r.measures;
  fmt::print("region             '{}': {} cells, {:.2f}% of A_T\n", name, c.cells,
             100 * c.area_share);
  fmt::print("IS(s), IS(s,s)     {:.4f}, {:.4f} bits  (eqs. 3.43-3.44), cluster index {:.4f}\n",
             c.is, c.is_internal, c.cluster_index);
  fmt::print("IcS(s), IcS(s,s)   {:.4f}, {:.4f} bits  (eqs. 3.37-3.40), cluster index {:.4f}\n",
             c.ic, c.ic_internal, c.ic_cluster_index);
  return r;
}

int run_scene(const ComplexityArgs& args, const std::optional<Slice>& slice) {
  Measured m = measure_scene(args, args.scene, "global lines", [&](const Measured& loaded) {
    if (!args.region.empty()) region_cells(loaded, args.region);
  });
  const SceneComplexity& s = m.s;
  print_measures(args, s);
  ComplexityReport report;
  report.scene = s;
  std::optional<PointMeasurement>& point = report.point;
  CellShares shares = channel_shares(*m.cells, m.counts);
  if (!args.point.empty()) {
    Point3 x(args.point[0], args.point[1], args.point[2]);
    point = PointMeasurement{
        x, point_complexity(*m.patches, *m.cells, shares, x, args.rays.value_or(100'000), args.seed)};
    if (point->measures.lost == point->measures.rays)
      throw_error(m.loc, "no direction from ({:g}, {:g}, {:g}) meets the scene's inner surfaces",
                  x.x, x.y, x.z);
    if (point->measures.lost > 0)
      warning(m.loc, fmt::format("{} of {} directions from the point meet no inner surface; "
                                 "the point fields leave them out",
                                 point->measures.lost, point->measures.rays));
    print_point(*point);
  }
  if (!args.region.empty()) report.region = measure_region(m, args.region, shares);
  if (args.spatial > 0)
    report.spatial = measure_spatial(args, m.loc, *m.patches, *m.cells, shares);
  if (slice)
    report.slice = measure_slice(args, m.loc, *slice, *m.patches, *m.cells, shares, m.camera);
  if (!args.json_file.empty()) write_text_file(args.json_file, complexity_json(report));
  print_summary(s.lines, s.segments, size_t(s.cells), m.seconds, args.json_file);
  return 0;
}

// Eqs. 3.33-3.36 over the frames, all cast with the same lines (the same seed), so that frames
// that do not differ give 0.
int run_animation(const ComplexityArgs& args) {
  std::vector<Measured> frames;
  std::vector<std::vector<JointEntry>> joints;
  size_t cell_count = 0;
  for (size_t k = 0; k < args.animation.size(); ++k) {
    std::string title = fmt::format("frame {}/{}", k + 1, args.animation.size());
    Measured m = measure_scene(args, args.animation[k], title.c_str());
    if (k == 0) cell_count = m.cells->size();
    if (m.cells->size() != cell_count)
      throw_error(m.loc, "this frame has {} cells, the first frame {}: an animation's frames must "
                  "have the same patches", m.cells->size(), cell_count);
    joints.push_back(segment_joint(m.counts));
    // Only the joints and the measures are kept from here on.
    m.cells.reset();
    m.patches.reset();
    m.counts = GlobalLineCounts{};
    frames.push_back(std::move(m));
  }
  AnimationMeasurement a;
  uint64_t lines = 0, segments = 0;
  double seconds = 0;
  for (const Measured& m : frames) {
    a.frames.push_back({m.path, m.s});
    lines += m.s.lines;
    segments += m.s.segments;
    seconds += m.seconds;
    fmt::print("frame {:<3} {}: IS {:.4f}, IcS {:.4f}, HS {:.4f}, escaped {:.4f}%\n",
               a.frames.size(), m.path, m.s.channel.IS, m.s.ic_s, m.s.channel.HS,
               100 * m.s.escaped_share);
  }
  for (size_t k = 0; k + 1 < frames.size(); ++k) {
    FramePair f = compare_frames(joints[k], joints[k + 1], int(cell_count));
    a.pairs.push_back(f);
    a.complexity += f.complexity;  // eq. 3.34
    a.euclidean += f.euclidean;
    fmt::print("frames {}-{}: Ca {:.4f}, De {:.4f}\n", k + 1, k + 2, f.complexity, f.euclidean);
  }
  fmt::print("animation  {} frames: Ca (eq. 3.34) {:.4f}, De (eq. 3.36) {:.4f}\n", frames.size(),
             a.complexity, a.euclidean);
  if (!args.json_file.empty()) write_text_file(args.json_file, animation_json(a));
  print_summary(lines, segments, size_t(frames.front().s.cells), seconds, args.json_file);
  return 0;
}

int run_complexity(const ComplexityArgs& args) {
  std::unique_ptr<tbb::global_control> threads;
  if (args.nthreads) {
    if (*args.nthreads < 1) throw_error(FileLoc{}, "--nthreads must be at least 1");
    threads = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, size_t(*args.nthreads));
  }
  if (args.scene.empty() == args.animation.empty())
    throw_error(FileLoc{}, "give either a SCENE or --animation with its frames");
  if (!args.animation.empty() &&
      (!args.point.empty() || !args.slice.empty() || !args.region.empty() || args.spatial > 0))
    throw_error(FileLoc{}, "--point, --slice, --region and --spatial measure one scene, not an "
                "--animation");
  if (args.lines < 1) throw_error(FileLoc{}, "--lines must be at least 1");
  if (args.subdivide < 0 || args.subdivide > kMaxSubdivisionLevels)
    throw_error(FileLoc{}, "--subdivide must be in 0..{}, got {}", kMaxSubdivisionLevels,
                args.subdivide);
  if (args.divisions < 1) throw_error(FileLoc{}, "--divisions must be at least 1");
  if (args.rays && *args.rays < 1) throw_error(FileLoc{}, "--rays must be at least 1");
  if (args.grid < 2 || args.grid > 1024) throw_error(FileLoc{}, "--grid must be in 2..1024");
  if (args.spatial < 0 || args.spatial > 256)
    throw_error(FileLoc{}, "--spatial must be in 1..256 points a side, got {}", args.spatial);
  if (!args.box.empty()) {
    if (args.spatial == 0) throw_error(FileLoc{}, "--box is the region of --spatial; give both");
    for (int a = 0; a < 3; ++a)
      if (!(args.box[a] < args.box[a + 3]))  // also refuses NaN
        throw_error(FileLoc{}, "--box x0 y0 z0 x1 y1 z1 needs x0 < x1, y0 < y1 and z0 < z1");
  }
  std::optional<Slice> slice;
  if (!args.slice.empty()) {
    try {
      slice = parse_slice(args.slice);
    } catch (const std::invalid_argument& e) {
      throw_error(FileLoc{}, "--slice: {}", e.what());
    }
    slice->width = slice->height = args.grid;
    for (const std::string& file : field_map_files(args.maps_prefix)) check_image_writable(file);
  }
  if (!args.json_file.empty()) check_folder_writable(args.json_file);
  return args.animation.empty() ? run_scene(args, slice) : run_animation(args);
}

}  // namespace

CLI::App* add_complexity_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<ComplexityArgs>();
  CLI::App* cmd = app.add_subcommand(
      "complexity",
      "Scene complexity from global lines (thesis §2.6): HP, HS, HJ, IS over the scene's "
      "patches, the continuous mutual information IcS and the discretisation error");
  cmd->add_option("scene", args->scene, "scene file (.pbrt or .mgf)");
  cmd->add_option("--animation", args->animation,
                  "animation complexity of these frames (scene files with the same patches)")
      ->expected(2, -1);
  cmd->add_option("--lines", args->lines, "number of global lines")->capture_default_str();
  cmd->add_option("--subdivide", args->subdivide,
                  "split every patch N times into four (4^N cells a patch)")
      ->capture_default_str();
  cmd->add_option("--divisions", args->divisions,
                  "curved shapes (spheres, disks, ...) become N x N patches")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the global lines")->capture_default_str();
  cmd->add_option("--point", args->point,
                  "also the point complexity and the entropy, MI and cross-entropy fields at x y z")
      ->expected(3);
  cmd->add_option("--rays", args->rays,
                  "directions cast from the --point (default 10^5) or each grid point of "
                  "--slice and --spatial (10^4)");
  cmd->add_option("--slice", args->slice,
                  "field maps on the plane AXIS=VALUE (x, y or z) across the scene's bounds, or "
                  "camera=DEPTH: the camera's view plane at that depth, seen through the film");
  cmd->add_option("--grid", args->grid, "field map points per side")->capture_default_str();
  cmd->add_option("--maps", args->maps_prefix,
                  "field map files: PREFIX.exr (a channel per field) and PREFIX.FIELD.png")
      ->capture_default_str();
  cmd->add_option("--region", args->region,
                  "region complexity and cluster index of the surfaces of ObjectInstance or MGF "
                  "object NAME");
  cmd->add_option("--spatial", args->spatial,
                  "also the spatial complexity Cr (eq. 3.47): mean Icp over N^3 grid points");
  cmd->add_option("--box", args->box,
                  "the region of --spatial: x0 y0 z0 x1 y1 z1 (default: the scene's bounds)")
      ->expected(6);
  cmd->add_option("--json", args->json_file, "also write the measures to this JSON file");
  cmd->add_flag("--strict", args->strict,
                "refuse a scene that is not closed (more than 0.1% of line ends escape)");
  cmd->add_option("--nthreads", args->nthreads,
                  "number of threads (default: all cores); results are the same for any");
  cmd->add_flag("--quiet", args->quiet, "no progress output");
  add_import_options(cmd, args->import);
  run = [args] { return run_complexity(*args); };
  return cmd;
}

}  // namespace entropic
