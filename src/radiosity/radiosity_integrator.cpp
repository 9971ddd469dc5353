// "radiosity": hierarchical radiosity as an integrator. Before the pixels, the scene is meshed
// into patches, the solver refines their quadtrees with the oracle and computes every
// element's radiosity B; camera rays then show B / pi at their first hit (Gouraud-shaded or
// flat), or, with finalgather, gather one bounce of it. Every surface is shown with its
// diffuse radiosity: radiosity models no glossy or specular transport (patches.h says how
// other materials become diffuse).
#include <sys/resource.h>

#include <fmt/format.h>

#include "core/memory.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "integrators/ray_integrator.h"
#include "lights/light_sampler.h"
#include "radiosity/gouraud.h"
#include "radiosity/mesh_export.h"
#include "radiosity/solution_file.h"
#include "radiosity/solver.h"
#include "scene/scene.h"

namespace entropic {
namespace {

enum class Shading { Gouraud, Flat };

struct RadiositySettings {
  std::string solver;
  std::string oracle_name;
  std::shared_ptr<const Oracle> oracle;
  SolverSettings solve;
  std::optional<double> min_area;  // default: a millionth of the total patch area
  PatchOptions patches;
  // Everything but the patches that shapes the solution, which a saved one must match.
  std::string solution_settings;
  Shading shading = Shading::Gouraud;
  bool final_gather = false;
  int gather_samples = 16;
  FileLoc loc;
};

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024;  // Linux reports kilobytes
}

std::string count(double n) {
  if (n >= 1e6) return fmt::format("{:.2f}M", n / 1e6);
  if (n >= 1e4) return fmt::format("{:.1f}k", n / 1e3);
  return fmt::format("{:.0f}", n);
}

class RadiosityIntegrator final : public RayIntegrator {
 public:
  explicit RadiosityIntegrator(RadiositySettings settings) : settings_(std::move(settings)) {}

  bool exports_mesh() const override { return true; }
  bool keeps_solution() const override { return true; }

  RenderStats render(Scene& scene, const RenderOptions& options) override {
    quiet_ = options.quiet;
    save_solution_ = options.save_solution;
    load_solution_ = options.load_solution;
    RenderStats stats = RayIntegrator::render(scene, options);
    auto t0 = SolverClock::now();
    if (scene.film->settings().write_maps)
      scene.film->add_picture(
          "mesh", mesh_picture(*scene.camera, scene.film->pixel_bounds(), scene.film->settings().scale,
                               [&](const Ray& ray) { return shade(ray); }));
    if (!options.export_mesh.empty()) write_mesh_ply(options.export_mesh, *tree_, *vertices_);
    describe(stats, seconds_since(t0));
    return stats;
  }

  RGB Li(const Scene&, const Ray& ray, Sampler& sampler, ScratchBuffer&, RayCounters& counters,
         FirstHit*) const override {
    ++counters.rays;
    std::optional<PatchHit> hit = patches_->intersect(ray);
    if (!hit) return RGB(0);
    if (!settings_.final_gather) return radiance(*hit);
    return final_gather(*hit, sampler, counters);
  }

 protected:
  void prepare(const Scene& scene) override {
    for (const auto& light : scene.lights)
      if (light->type() != LightType::Area)
        throw_error(settings_.loc,
                    "the radiosity integrator supports area lights (AreaLightSource \"diffuse\", "
                    "MGF emitters) only; this scene has a{} light",
                    light->type() == LightType::Infinite  ? "n infinite"
                    : light->type() == LightType::DeltaDirection ? " distant"
                                                                  : " point or spot");
    auto t0 = SolverClock::now();
    patches_ = std::make_unique<PatchScene>(scene, settings_.patches);
    const std::vector<Patch>& patches = patches_->patches();
    bool emits = false;
    for (const Patch& p : patches) emits |= !p.emission.is_black();
    if (!emits)
      warn(settings_.loc, "radiosity: the scene has no emitting surfaces; the image is black");
    if (!settings_.solve.epsilon && settings_.solve.target_elements < patches.size())
      warn(settings_.loc,
           "radiosity: targetelements {} is below the scene's {} patches; no patch is subdivided",
           settings_.solve.target_elements, patches.size());
    check_memory(patches.size());
    patch_seconds_ = seconds_since(t0);

    light_sampler_ = make_light_sampler("power", scene.lights);
    tree_ = std::make_unique<ElementTree>(patches);
    SolverSettings solve = settings_.solve;
    solve.min_area = settings_.min_area.value_or(1e-6 * patches_->total_area());
    solve.quiet = quiet_;
    t0 = SolverClock::now();
    if (!load_solution_.empty()) {
      solver_stats_ = load_solution(load_solution_, settings_.solution_settings, *patches_, *tree_);
    } else {
      auto solve_with = settings_.solver == "galerkin" ? solve_galerkin : solve_stochastic;
      solver_stats_ = solve_with(*patches_, *tree_, *settings_.oracle, solve);
    }
    solve_seconds_ = seconds_since(t0);
    if (!save_solution_.empty())
      save_solution(save_solution_, settings_.solution_settings, *patches_, *tree_, solver_stats_);
    vertices_ = std::make_unique<VertexRadiosity>(*tree_);
  }

 private:
  // Refuses, before allocating, a solution that would not fit in memory.
  void check_memory(size_t patches) const {
    constexpr double kHitBytes = 96, kElementBytes = sizeof(Element) + 4 * sizeof(RGB);
    double elements = std::max<double>(double(settings_.solve.target_elements), 2.0 * patches);
    double bytes = double(settings_.solve.rays) * kHitBytes + elements * kElementBytes;
    if (auto shortfall = memory_shortfall(bytes))
      throw_error(settings_.loc,
                  "radiosity: {} rays and {} elements would need {}; lower \"rays\" or "
                  "\"targetelements\"",
                  settings_.solve.rays, elements, *shortfall);
  }

  // One bounce from the solution: direct light by light sampling (as the path tracer's
  // next-event estimation) and indirect light by gathering the reflected radiosity B - E with
  // cosine-distributed rays; gathering the emitters' radiosity by cosine rays instead would
  // be far noisier for small lights. Both estimators' pdfs cancel the diffuse BRDF's 1 / pi
  // and cosine where they can:
  //   L = E / pi + rho / pi * mean(L_e cos / pdf) + rho * mean((B(y) - E(y)) / pi).
  RGB final_gather(const PatchHit& hit, Sampler& sampler, RayCounters& counters) const {
    const Patch& patch = patches_->patches()[hit.patch];
    SurfaceInteraction at;
    at.p = hit.p;
    at.n = patch.normal;
    at.ns = patch.normal;
    Frame frame = Frame::from_z(patch.normal);
    RGB direct(0), indirect(0);
    LightSampleContext ctx{at.p, at.n, at.ns};
    for (int k = 0; k < settings_.gather_samples; ++k) {
      float ul = sampler.get_1d();
      Point2 u = sampler.get_2d();
      if (auto chosen = light_sampler_->sample(ctx, ul)) {
        auto ls = chosen->light->sample_li(ctx, u);
        float cos = ls ? dot(ls->wi, at.n) : 0;
        if (cos > 0 && ls->pdf > 0 && !ls->L.is_black()) {
          ++counters.shadow_rays;
          if (!patches_->occluded(at.spawn_ray_to(ls->p_light)))
            direct += ls->L * (cos / (chosen->pmf * ls->pdf));
        }
      }
      Vec3 d = frame.from_local(sample_cosine_hemisphere(sampler.get_2d()));
      ++counters.rays;
      if (std::optional<PatchHit> y = patches_->intersect(at.spawn_ray(d))) {
        const Patch& source = patches_->patches()[y->patch];
        indirect += clamp_zero(shade_hit(*y).color - source.emission * kInvPi);
      }
    }
    float inv = 1.0f / float(settings_.gather_samples);
    return patch.emission * kInvPi + patch.reflectance * (direct * (kInvPi * inv) + indirect * inv);
  }

  // The radiance a patch hit shows: B / pi at the hit's leaf.
  RGB radiance(const PatchHit& hit) const { return shade_hit(hit).color; }

  ShadedHit shade_hit(const PatchHit& hit) const {
    auto [a, b] = patches_->patches()[hit.patch].coordinates(hit.p);
    int leaf = tree_->leaf_at(hit.patch, &a, &b);
    RGB B = settings_.shading == Shading::Flat ? (*tree_)[leaf].radiosity : vertices_->at(leaf, a, b);
    return {clamp_zero(B) * kInvPi, leaf};
  }

  ShadedHit shade(const Ray& ray) const {
    std::optional<PatchHit> hit = patches_->intersect(ray);
    return hit ? shade_hit(*hit) : ShadedHit{};
  }

  void describe(RenderStats& stats, double output_seconds) const {
    const SolverStats& s = solver_stats_;
    size_t lit = 0;
    for (int e = 0; e < int(tree_->size()); ++e)
      if ((*tree_)[e].is_leaf() && !(*tree_)[e].radiosity.is_black()) ++lit;
    stats.method_summary = fmt::format(
        "radiosity {} + {}: {} elements ({} lit), {} rays + {} form-factor rays, {} iteration{}, "
        "{:.2f} s {}",
        settings_.solver, settings_.oracle_name, tree_->leaf_count(), lit, count(double(s.power_rays)),
        count(double(s.form_factor_rays)), s.iterations, s.iterations == 1 ? "" : "s", solve_seconds_,
        load_solution_.empty() ? "solve" : "loading the solution '" + load_solution_ + "'");
    const PatchStats& p = patches_->stats();
    stats.method_details = {
        fmt::format("patches          {} ({} quads, {} triangles; two-sided polygons have a "
                    "patch per side)",
                    patches_->patches().size(), p.quads, p.triangles),
        fmt::format("dropped          {} zero-area polygons, {} pass-through (interface) "
                    "primitives; {} curved cells split in two",
                    p.zero_area, p.pass_through, p.non_planar),
        fmt::format("elements         {} leaves ({} with radiosity), {} in all", tree_->leaf_count(),
                    lit, tree_->size()),
        fmt::format("oracle           {} links evaluated, {} lines each, last epsilon {:.6g}; its "
                    "kernels {:.1f}% of the refinement's thread time",
                    s.oracle_calls, settings_.oracle->lines(), s.epsilon,
                    s.refine_thread_seconds > 0 ? 100 * s.oracle_seconds / s.refine_thread_seconds : 0),
        fmt::format("rays             {} power distribution ({} left the scene), {} form factors",
                    s.power_rays, s.escaped_rays, s.form_factor_rays),
        fmt::format("iterations       {} (power left unshot: {:.3g}% of the emitted)", s.iterations,
                    100 * s.unshot_fraction),
        fmt::format("limits           {} leaves at minarea, {} point pairs closer than the "
                    "distance bound",
                    s.at_min_area, s.singular_pairs),
        fmt::format("time             {:.3f} s meshing, {:.3f} s shooting, {:.3f} s refining, "
                    "{:.3f} s push-pull, {:.3f} s pictures and export",
                    patch_seconds_, s.shoot_seconds, s.refine_seconds, s.push_pull_seconds,
                    output_seconds),
        fmt::format("peak memory      {:.0f} MiB", peak_memory_mb())};
    if (settings_.solver == "galerkin")
      stats.method_details.push_back(fmt::format(
          "galerkin         {} links after {} refinement rounds; {:.3f} s gathering", s.links,
          s.rounds, s.gather_seconds));
  }

  RadiositySettings settings_;
  bool quiet_ = false;
  std::string save_solution_, load_solution_;
  std::unique_ptr<PatchScene> patches_;
  std::unique_ptr<ElementTree> tree_;
  std::unique_ptr<VertexRadiosity> vertices_;
  std::unique_ptr<LightSampler> light_sampler_;  // final gathering's direct light
  SolverStats solver_stats_;
  double patch_seconds_ = 0, solve_seconds_ = 0;
};

std::shared_ptr<Integrator> create(const ParamDict& params, const IntegratorContext&) {
  RadiositySettings s;
  s.loc = params.loc();
  s.solver = params.get_string("solver", "stochastic");
  if (s.solver != "stochastic" && s.solver != "galerkin")
    throw_error(params.find("solver")->loc,
                "unknown radiosity solver '{}'; valid: stochastic, galerkin", s.solver);
  long long rays = params.get_int("rays", 1000000);
  if (rays < 1) throw_error(params.find("rays")->loc, "'rays' must be at least 1");
  s.solve.rays = uint64_t(rays);
  if (params.has("epsilon") && params.has("targetelements"))
    throw_error(params.find("targetelements")->loc,
                "give either \"epsilon\" or \"targetelements\", not both");
  if (params.has("epsilon")) {
    float epsilon = params.get_float("epsilon", 0);
    if (!(epsilon >= 0) || !std::isfinite(epsilon))
      throw_error(params.find("epsilon")->loc, "'epsilon' must be a finite number >= 0");
    s.solve.epsilon = epsilon;
  } else {
    int target = params.get_int("targetelements", 10000);
    if (target < 1) throw_error(params.find("targetelements")->loc, "'targetelements' must be at least 1");
    s.solve.target_elements = size_t(target);
  }
  if (params.has("minarea")) {
    float min_area = params.get_float("minarea", 0);
    if (!(min_area >= 0)) throw_error(params.find("minarea")->loc, "'minarea' must be >= 0");
    s.min_area = min_area;
  }
  s.solve.max_iterations = params.get_int("maxiterations", 50);
  if (s.solve.max_iterations < 1)
    throw_error(params.find("maxiterations")->loc, "'maxiterations' must be at least 1");
  s.solve.seed = uint64_t(params.get_int("seed", 0));
  s.patches.divisions = params.get_int("divisions", 8);
  if (s.patches.divisions < 1)
    throw_error(params.find("divisions")->loc, "'divisions' must be at least 1");
  std::string shading = params.get_string("shading", "gouraud");
  if (shading != "gouraud" && shading != "flat")
    throw_error(params.find("shading")->loc, "unknown shading '{}'; valid: gouraud, flat", shading);
  s.shading = shading == "flat" ? Shading::Flat : Shading::Gouraud;
  s.final_gather = params.get_bool("finalgather", false);
  s.gather_samples = params.get_int("gathersamples", 16);
  if (s.gather_samples < 1)
    throw_error(params.find("gathersamples")->loc, "'gathersamples' must be at least 1");
  s.oracle_name = params.get_string("oracle", "tp");
  const Parameter* oracle_param = params.find("oracle");
  ParamDict oracle_params = params.take_undeclared();
  s.solution_settings = fmt::format(
      "solver {} oracle {} [{}] rays {} {} {} minarea {} maxiterations {} seed {} divisions {}",
      s.solver, s.oracle_name, canonical_text(oracle_params), s.solve.rays,
      s.solve.epsilon ? "epsilon" : "targetelements",
      s.solve.epsilon ? fmt::format("{:a}", *s.solve.epsilon) : std::to_string(s.solve.target_elements),
      s.min_area ? fmt::format("{:a}", *s.min_area) : "default", s.solve.max_iterations,
      s.solve.seed, s.patches.divisions);
  s.oracle = oracle_registry().create(s.oracle_name, std::move(oracle_params), OracleContext{},
                                      oracle_param ? oracle_param->loc : params.loc());
  return std::make_shared<RadiosityIntegrator>(std::move(s));
}

const Registrar kRegistrar(
    integrator_registry(),
    PluginInfo{"", "radiosity",
               "Hierarchical radiosity (diffuse global illumination on an adaptive mesh); "
               "parameters it does not declare go to the oracle (e.g. \"integer lines\")",
               {{"solver", "string", "stochastic",
                 "stochastic: hierarchical Monte Carlo radiosity (stochastic Jacobi); galerkin: "
                 "deterministic hierarchical radiosity with links and clusters (Jacobi, BF "
                 "refinement)"},
                {"oracle", "string", "tp", "refinement oracle (entropic --list-plugins)"},
                {"rays", "integer", "1000000", "power-distribution rays in all (stochastic)"},
                {"epsilon", "float", "", "oracle threshold: refine while rho_i tau_ij B_j >= it"},
                {"targetelements", "integer", "10000",
                 "instead of epsilon: end with this many leaf elements (the threshold is found)"},
                {"minarea", "float", "", "no element smaller; default 1e-6 of the total area"},
                {"maxiterations", "integer", "50",
                 "iterations at most (galerkin: per refinement round)"},
                {"seed", "integer", "0", "random seed of the solution"},
                {"divisions", "integer", "8",
                 "spheres, disks, cylinders and curved patches become divisions^2 patches"},
                {"shading", "string", "gouraud",
                 "gouraud (radiosity interpolated at element corners) or flat"},
                {"finalgather", "bool", "false", "gather one bounce of radiosity per camera hit"},
                {"gathersamples", "integer", "16", "final-gather rays per camera sample"}}},
    create);

}  // namespace
}  // namespace entropic
