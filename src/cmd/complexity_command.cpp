#include "cmd/complexity_command.h"

#include <fmt/format.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "builder/build.h"
#include "cmd/import_options.h"
#include "complexity/cells.h"
#include "complexity/complexity_json.h"
#include "complexity/field_grid.h"
#include "complexity/field_maps.h"
#include "complexity/point_complexity.h"
#include "complexity/scene_complexity.h"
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
  std::optional<uint64_t> rays;  // default: 10^5 at a --point, 10^4 a grid point
  std::string slice, maps_prefix = "complexity";
  int grid = 64;
  bool strict = false, quiet = false;
  std::optional<int> nthreads;
  ImportOptions import;
};

std::string rate(double per_second) {
  if (per_second >= 1e6) return fmt::format("{:.2f} M", per_second / 1e6);
  if (per_second >= 1e3) return fmt::format("{:.1f} k", per_second / 1e3);
  return fmt::format("{:.0f} ", per_second);
}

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

SliceMeasurement measure_slice(const ComplexityArgs& args, const Slice& slice,
                               const PatchScene& patches, const ElementTree& cells,
                               const CellShares& shares) {
  SliceMeasurement m;
  m.slice = slice;
  m.rays = args.rays.value_or(10'000);
  ProgressReporter progress((long long)slice.width * slice.height, "field maps", args.quiet);
  FieldGrid grid =
      field_grid(patches, cells, shares, patches.bounds(), slice, m.rays, args.seed, &progress);
  progress.done();
  m.ranges = write_field_maps(grid, args.maps_prefix, std::max(1, 256 / slice.width));
  m.files = field_map_files(args.maps_prefix);
  fmt::print("field maps         {}={:g}, {}x{} points, {} directions each -> {}.*\n",
             char('x' + slice.axis), slice.value, slice.width, slice.height, m.rays,
             args.maps_prefix);
  for (const FieldRange& r : m.ranges)
    fmt::print("  {:<16} [{:.3f}, {:.3f}]\n", r.name, r.min, r.max);
  return m;
}

int run_complexity(const ComplexityArgs& args) {
  std::unique_ptr<tbb::global_control> threads;
  if (args.nthreads) {
    if (*args.nthreads < 1) throw_error(FileLoc{}, "--nthreads must be at least 1");
    threads = std::make_unique<tbb::global_control>(
        tbb::global_control::max_allowed_parallelism, size_t(*args.nthreads));
  }
  if (args.lines < 1) throw_error(FileLoc{}, "--lines must be at least 1");
  if (args.subdivide < 0 || args.subdivide > kMaxSubdivisionLevels)
    throw_error(FileLoc{}, "--subdivide must be in 0..{}, got {}", kMaxSubdivisionLevels,
                args.subdivide);
  if (args.divisions < 1) throw_error(FileLoc{}, "--divisions must be at least 1");
  if (args.rays && *args.rays < 1) throw_error(FileLoc{}, "--rays must be at least 1");
  if (args.grid < 2 || args.grid > 1024) throw_error(FileLoc{}, "--grid must be in 2..1024");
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

  FileLoc scene_loc{source_file(args.scene)};
  BuiltScene built = build_scene(read_scene_file(args.scene, args.import));
  PatchOptions patch_options;
  patch_options.divisions = args.divisions;
  patch_options.all_two_sided = true;
  patch_options.material_warnings = false;  // the measures are purely geometric
  PatchScene patches(built.scene, patch_options);
  if (patches.patches().empty())
    throw_error(scene_loc, "the scene has no surfaces: scene complexity needs geometry");
  ElementTree cells = uniform_cells(patches.patches(), args.subdivide);

  auto t0 = std::chrono::steady_clock::now();
  ProgressReporter progress((long long)args.lines, "global lines", args.quiet);
  GlobalLineCounts counts = cast_global_lines(patches, cells, {args.lines, args.seed}, &progress);
  progress.done();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  SceneComplexity s;
  try {
    s = scene_complexity(cells, counts);
  } catch (const std::runtime_error& e) {
    throw_error(scene_loc, "{}", e.what());
  }
  if (s.escaped_share > kEscapeBound) {
    std::string why = fmt::format(
        "{:.3f}% of the line ends on the scene's surfaces escape (bound {:g}%): the scene is "
        "not closed, and the measures assume it is",
        100 * s.escaped_share, 100 * kEscapeBound);
    if (args.strict) throw_error(scene_loc, "{} (--strict)", why);
    warning(scene_loc, why);
  }
  // The bias is first-order: beyond a tenth of IS it is no longer a small correction.
  if (s.is_sampling_bias > 0.1 * std::max(s.channel.IS, 1e-3))
    warning(scene_loc, fmt::format("IS is biased upwards by about {:.3g} bits: {} cells need more "
                                   "than {} lines (raise --lines or lower --subdivide)",
                                   s.is_sampling_bias, s.cells, s.lines));
  print_measures(args, s);
  std::optional<PointMeasurement> point;
  if (!args.point.empty()) {
    Point3 x(args.point[0], args.point[1], args.point[2]);
    point = PointMeasurement{
        x, point_complexity(patches, cells, channel_shares(cells, counts), x,
                            args.rays.value_or(100'000), args.seed)};
    if (point->measures.lost == point->measures.rays)
      throw_error(scene_loc, "no direction from ({:g}, {:g}, {:g}) meets the scene's inner surfaces",
                  x.x, x.y, x.z);
    if (point->measures.lost > 0)
      warning(scene_loc, fmt::format("{} of {} directions from the point meet no inner surface; "
                                     "the point fields leave them out",
                                     point->measures.lost, point->measures.rays));
    print_point(*point);
  }
  std::optional<SliceMeasurement> maps;
  if (slice) maps = measure_slice(args, *slice, patches, cells, channel_shares(cells, counts));
  if (!args.json_file.empty()) write_text_file(args.json_file, complexity_json(s, point, maps));
  fmt::print(stderr, "entropic complexity: {} lines, {} segments, {} cells in {:.2f} s: {}lines/s, {}segments/s{}\n",
             s.lines, s.segments, s.cells, seconds, rate(double(s.lines) / seconds),
             rate(double(s.segments) / seconds),
             args.json_file.empty() ? "" : " -> " + args.json_file);
  return 0;
}

}  // namespace

CLI::App* add_complexity_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<ComplexityArgs>();
  CLI::App* cmd = app.add_subcommand(
      "complexity",
      "Scene complexity from global lines (thesis §2.6): HP, HS, HJ, IS over the scene's "
      "patches, the continuous mutual information IcS and the discretisation error");
  cmd->add_option("scene", args->scene, "scene file (.pbrt or .mgf)")->required();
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
                  "directions cast from the --point (default 10^5) or each grid point (10^4)");
  cmd->add_option("--slice", args->slice,
                  "field maps on the plane AXIS=VALUE (x, y or z) across the scene's bounds");
  cmd->add_option("--grid", args->grid, "field map points per side")->capture_default_str();
  cmd->add_option("--maps", args->maps_prefix,
                  "field map files: PREFIX.exr (a channel per field) and PREFIX.FIELD.png")
      ->capture_default_str();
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
