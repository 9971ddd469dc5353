// "bdpt": bidirectional path tracing as in pbrt-v4. Every pixel sample traces a camera subpath
// and a light subpath and joins every prefix of one to every prefix of the other (the (s, t)
// strategies: s light vertices, t camera vertices), weighting each by multiple importance
// sampling (Veach's thesis, eq. 10.9). Strategies with t = 1 (light tracing) join the light
// subpath to the lens and splat to whatever pixel they land in; the film sums splats in fixed
// point, so the image stays bitwise the same for any number of threads.
//
// In participating media subpaths scatter where delta tracking finds a real collision (the
// Henyey-Greenstein phase function is such a vertex's BSDF) and connections carry
// ratio-tracking transmittance, through surfaces without a BSDF, as pbrt-v4's bdpt. One hero
// colour channel, chosen per camera ray, samples the distances of both subpaths and of the
// connection; the channels' density ratios of the whole path (each vertex's r_u times the
// connection's) divide its contribution, the one-sample balance heuristic over channels that
// volpath uses (pbrt-v4's bdpt keeps the hero wavelength's estimate alone). The emission of
// media is not rendered, as in pbrt-v4's bdpt (a warning says so).
#include "integrators/bdpt.h"

#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "integrators/bdpt_vertex.h"
#include "integrators/light_sample.h"
#include "integrators/path_settings.h"
#include "integrators/ray_integrator.h"
#include "media/majorant_tracking.h"
#include "scene/scene.h"

namespace entropic {
namespace {

class BdptIntegrator final : public RayIntegrator {
 public:
  explicit BdptIntegrator(BdptSettings s) : s_(std::move(s)) {}

  RenderStats render(Scene& scene, const RenderOptions& options) override {
    if (!scene.camera->has_importance())
      throw_error(s_.loc,
                  "integrator '{}' connects light paths to the lens, which only a static "
                  "\"perspective\" camera supports",
                  name());
    if (scene.sampler->adaptive())
      throw_error(s_.loc,
                  "integrator '{}' needs a sampler with a fixed number of samples per pixel "
                  "(its light paths splat to every pixel); not \"adaptive\"",
                  name());
    for (const auto& medium : scene.media)
      if (medium->is_emissive()) {
        warn(s_.loc,
             "integrator '{}' does not render the emission of participating media (as "
             "pbrt-v4's bdpt); \"volpath\" does",
             name());
        break;
      }
    return RayIntegrator::render(scene, options);
  }

  bool renders_media() const override { return true; }

  RGB Li(const Scene& scene, const Ray& ray, Sampler& sampler, ScratchBuffer& scratch,
         RayCounters& counters, FirstHit* first_hit) const override;
  // Light subpaths land on any pixel, and their scale counts the whole film's samples.
  bool splats() const override { return true; }

 protected:
  void prepare(const Scene& scene) override {
    light_sampler_ = make_light_sampler(s_.path.light_sampler, scene.lights);
    // Importance is normalised over the whole image and one light subpath is traced per
    // pixel sample of the (possibly cropped) film: a pixel's splats, times the number of
    // pixels in the image over the number of light subpaths, estimate its value.
    const Film& film = *scene.film;
    double paths = double(film.pixel_bounds().area()) * scene.sampler->samples_per_pixel();
    Point2i full = film.full_resolution();
    scene.film->set_splat_scale(float(double(full.x) * full.y / paths));
  }

 private:
  // Extends `path` from its last vertex along `ray`, which starts in `medium`, by up to
  // `max_depth` scattering vertices (plus, for camera subpaths, one for the environment an
  // escaping ray reaches). `pdf` is the solid-angle density of the ray's direction; the hero
  // `channel` samples distances in media.
  void random_walk(const Scene& scene, Ray ray, const Medium* medium, Sampler& sampler,
                   ScratchBuffer& scratch, RGB beta, float pdf, int max_depth,
                   TransportMode mode, int channel, std::vector<Vertex>& path,
                   RayCounters& counters) const;
  void camera_subpath(const Scene& scene, const Ray& ray, Sampler& sampler,
                      ScratchBuffer& scratch, int channel, std::vector<Vertex>& path,
                      RayCounters& counters) const;
  void light_subpath(const Scene& scene, Sampler& sampler, ScratchBuffer& scratch, int channel,
                     std::vector<Vertex>& path, RayCounters& counters) const;
  // The contribution of strategy (s, t), MIS weight included; for t = 1 `p_raster` receives
  // where on the film it lands.
  RGB connect(const Scene& scene, const std::vector<Vertex>& light,
              const std::vector<Vertex>& camera, int s, int t, int channel, Sampler& sampler,
              RayCounters& counters, Point2& p_raster) const;
  // Joins light subpath vertex `qs` to a point `lens` sampled on the lens (the t = 1
  // strategy), unweighted; `p_raster` receives where it lands. A light vertex itself (s = 1,
  // for lightpath: bdpt's s = 0 strategies see lights) sends its emission towards the lens.
  RGB connect_to_lens(const Scene& scene, const Vertex& qs, int channel, Sampler& sampler,
                      RayCounters& counters, Vertex& lens, Point2& p_raster) const;
  // lightpath's sample: a light subpath, every vertex of it splatted through the lens.
  void trace_light_only(const Scene& scene, Sampler& sampler, ScratchBuffer& scratch,
                        int channel, RayCounters& counters) const;
  // The MIS weight of strategy (s, t); `sampled` replaces light[0] (s = 1) or camera[0]
  // (t = 1), the vertex that connect() sampled.
  float mis_weight(const Scene& scene, const std::vector<Vertex>& light,
                   const std::vector<Vertex>& camera, const Vertex* sampled, int s,
                   int t) const;

  const char* name() const { return s_.light_tracing_only ? "lightpath" : "bdpt"; }

  BdptSettings s_;
  std::unique_ptr<LightSampler> light_sampler_;
};

void BdptIntegrator::random_walk(const Scene& scene, Ray ray, const Medium* medium,
                                 Sampler& sampler, ScratchBuffer& scratch, RGB beta, float pdf,
                                 int max_depth, TransportMode mode, int channel,
                                 std::vector<Vertex>& path, RayCounters& counters) const {
  if (max_depth == 0) return;
  const TransportMode reverse =
      mode == TransportMode::Radiance ? TransportMode::Importance : TransportMode::Radiance;
  int bounces = 0;
  bool any_non_specular = false;
  RGB r_u(1);
  // Russian roulette on the throughput relative to the subpath's start (a light subpath's
  // beta carries the light's power), over the channels' mean density ratio so that the
  // chance does not depend on the hero channel. pbrt-v4's bdpt has none, so its maxdepth
  // alone bounds the O(depth^2) connections; dividing by the survival chance keeps every
  // strategy unbiased, and the MIS weights, ratios of the densities without it, still sum to
  // one.
  const float rr_scale = 1 / beta.max_component();
  auto survives = [&] {
    return survives_russian_roulette(beta * rr_scale / r_u.average(), bounces, sampler, beta) &&
           !beta.is_black();
  };
  for (;;) {
    ++counters.rays;
    std::optional<SurfaceInteraction> si = scene.intersect(ray);
    if (medium) {  // delta tracking up to the surface (pbrt-v4's RandomWalk)
      bool scattered = false, terminated = false;
      float u_walk = sampler.get_1d(), u = sampler.get_1d();
      PCG32 rng = walk_rng(u_walk, ray);
      RGB T_maj = sample_majorant_collisions(
          *medium, ray, si ? si->t : kInfinity, u, rng, channel, [&](const MediumCollision& c) {
            MediumEvent event = sample_medium_event(c, channel, rng.uniform());
            if (event == MediumEvent::Null) {
              terminated = !weight_null_collision(c, channel, beta, r_u, nullptr);
              return !terminated;
            }
            terminated = true;
            if (event == MediumEvent::Absorb) return false;
            weight_scattering(c, channel, beta, r_u);
            if (beta.is_black() || r_u.is_black()) return false;
            Vertex v;
            v.type = VertexType::Medium;
            v.si.p = c.p;
            v.si.wo = -normalize(ray.d);
            v.si.time = ray.time;
            v.medium = medium;
            v.beta = beta;
            v.r_u = r_u;
            v.pdf_fwd = path.back().convert_density(pdf, v);
            path.push_back(v);
            if (++bounces >= max_depth) return false;
            PhaseSample ps = medium->phase().sample_p(v.si.wo, sampler.get_2d());
            // Exact sampling: p / pdf = 1 leaves beta alone, and the phase function is
            // symmetric, so the reverse density is the same.
            pdf = ps.p;
            Vertex& prev = path[path.size() - 2];
            prev.pdf_rev = path.back().convert_density(ps.p, prev);
            any_non_specular = true;
            ray = Ray{c.p, ps.wi, kInfinity, ray.time};
            terminated = false;
            scattered = true;
            return false;
          });
      if (terminated) return;
      if (scattered) {
        if (!survives()) return;
        continue;
      }
      if (!weight_passage(T_maj, channel, beta, r_u, nullptr)) return;
    }
    if (!si) {
      if (mode == TransportMode::Radiance) {  // the environment, as a light vertex
        Vertex v;
        v.type = VertexType::Light;
        v.si.p = ray.at(1);
        v.medium = medium;
        v.beta = beta;
        v.r_u = r_u;
        v.pdf_fwd = pdf;
        path.push_back(v);
      }
      return;
    }
    BSDF bsdf = surface_bsdf(*si, scratch);
    if (!bsdf) {  // "interface": not a vertex, the ray goes on into the medium behind it
      medium = si->medium_towards(ray.d, medium);
      ray = si->spawn_ray(ray.d);
      continue;
    }
    Vertex v;
    v.si = *si;
    v.bsdf = bsdf;
    v.medium = medium;
    v.beta = beta;
    v.r_u = r_u;
    v.pdf_fwd = path.back().convert_density(pdf, v);
    path.push_back(v);
    if (++bounces >= max_depth) return;

    Vertex& here = path.back();
    Vertex& prev = path[path.size() - 2];
    if (s_.path.regularize && any_non_specular) here.bsdf.regularize();
    float uc = sampler.get_1d();
    Point2 u = sampler.get_2d();
    auto bs = here.bsdf.sample_f(si->wo, uc, u, mode);
    if (!bs) return;
    pdf = bs->pdf_is_proportional ? here.bsdf.pdf(si->wo, bs->wi, mode) : bs->pdf;
    any_non_specular |= !bs->is_specular();
    beta *= bs->f * (abs_dot(bs->wi, si->ns) / bs->pdf *
                     shading_normal_correction(*si, si->wo, bs->wi, mode));
    float pdf_rev = here.bsdf.pdf(bs->wi, si->wo, reverse);
    if (bs->is_specular()) {  // no connection reaches a specular vertex: MIS skips it
      here.delta = true;
      pdf = pdf_rev = 0;
    }
    prev.pdf_rev = here.convert_density(pdf_rev, prev);
    if (!survives()) return;
    medium = si->medium_towards(bs->wi, medium);
    ray = si->spawn_ray(bs->wi);
  }
}

void BdptIntegrator::camera_subpath(const Scene& scene, const Ray& ray, Sampler& sampler,
                                    ScratchBuffer& scratch, int channel,
                                    std::vector<Vertex>& path, RayCounters& counters) const {
  Vertex camera;
  camera.type = VertexType::Camera;
  camera.si.p = ray.o;
  camera.medium = scene.camera_medium;
  camera.beta = RGB(1);  // the film's filter weight is applied to the returned radiance
  path.push_back(camera);
  float pdf_dir = scene.camera->pdf_We(ray).dir;
  random_walk(scene, ray, camera.medium, sampler, scratch, RGB(1), pdf_dir,
              s_.path.max_depth + 1, TransportMode::Radiance, channel, path, counters);
}

void BdptIntegrator::light_subpath(const Scene& scene, Sampler& sampler, ScratchBuffer& scratch,
                                   int channel, std::vector<Vertex>& path,
                                   RayCounters& counters) const {
  float ul = sampler.get_1d();
  Point2 u_pos = sampler.get_2d();
  Point2 u_dir = sampler.get_2d();
  auto chosen = light_sampler_->sample(ul);
  if (!chosen) return;
  auto le = chosen->light->sample_le(u_pos, u_dir);
  if (!le || le->L.is_black() || !(le->pdf_pos > 0) || !(le->pdf_dir > 0)) return;
  Vertex v;
  v.type = VertexType::Light;
  v.light = chosen->light;
  v.si.p = le->ray.o;
  v.si.n = v.si.ns = le->n;
  v.si.uv = le->uv;
  v.medium = v.light->medium_towards(le->n, le->ray.d);
  v.beta = le->L;
  v.pdf_fwd = chosen->pmf * le->pdf_pos;
  path.push_back(v);
  float cos_theta = v.on_surface() ? abs_dot(le->n, le->ray.d) : 1;
  RGB beta = le->L * (cos_theta / (chosen->pmf * le->pdf_pos * le->pdf_dir));
  random_walk(scene, le->ray, v.medium, sampler, scratch, beta, le->pdf_dir, s_.path.max_depth,
              TransportMode::Importance, channel, path, counters);
  if (path[0].is_infinite_light()) {
    // Parallel rays from a disk: the first hit's density is the disk's, and the light
    // vertex's own is that of its direction.
    if (path.size() > 1) {
      path[1].pdf_fwd = le->pdf_pos;
      if (path[1].on_surface()) path[1].pdf_fwd *= abs_dot(le->ray.d, path[1].si.n);
    }
    path[0].pdf_fwd = infinite_light_density(scene, *light_sampler_, -le->ray.d);
  }
}

RGB BdptIntegrator::connect(const Scene& scene, const std::vector<Vertex>& light,
                            const std::vector<Vertex>& camera, int s, int t, int channel,
                            Sampler& sampler, RayCounters& counters, Point2& p_raster) const {
  // A camera subpath that escaped only counts as seeing the environment (s = 0).
  if (t > 1 && s != 0 && camera[t - 1].type == VertexType::Light) return RGB(0);
  RGB L(0);
  RGB r(1);  // the path's channel density ratios, besides the subpaths' own
  Vertex sampled;
  if (s == 0) {
    const Vertex& pt = camera[t - 1];
    if (pt.is_light()) L = pt.Le(scene, camera[t - 2]) * pt.beta / pt.r_u.average();
  } else if (t == 1) {
    L = connect_to_lens(scene, light[s - 1], channel, sampler, counters, sampled, p_raster);
  } else if (s == 1) {
    const Vertex& pt = camera[t - 1];
    if (!pt.is_connectible()) return RGB(0);
    auto chosen = choose_light_sample(*light_sampler_,
                                      LightSampleContext{pt.p(), pt.si.n, pt.si.ns}, sampler,
                                      LightChoice::Global);
    if (!chosen) return RGB(0);
    sampled.type = VertexType::Light;
    sampled.light = chosen->light;
    sampled.si.p = chosen->li.p_light;
    sampled.si.n = sampled.si.ns = chosen->li.n_light;
    sampled.beta = chosen->li.L / chosen->pdf;
    sampled.pdf_fwd = sampled.pdf_light_origin(scene, pt, *light_sampler_);
    L = pt.beta * pt.f(sampled, TransportMode::Radiance) * sampled.beta;
    if (pt.on_surface()) L *= abs_dot(chosen->li.wi, pt.si.ns);
    if (L.is_black()) return RGB(0);
    L *= transmittance(scene, pt, sampled, channel, r, counters);
    L = L / (pt.r_u * r).average();
  } else {
    const Vertex& qs = light[s - 1];
    const Vertex& pt = camera[t - 1];
    if (!qs.is_connectible() || !pt.is_connectible()) return RGB(0);
    L = qs.beta * qs.f(pt, TransportMode::Importance) * pt.f(qs, TransportMode::Radiance) *
        pt.beta;
    if (L.is_black()) return RGB(0);
    L *= connection_g(scene, qs, pt, channel, r, counters);
    L = L / (qs.r_u * pt.r_u * r).average();
  }
  if (L.is_black()) return RGB(0);
  bool replaced = s == 1 || t == 1;
  return L * mis_weight(scene, light, camera, replaced ? &sampled : nullptr, s, t);
}

RGB BdptIntegrator::connect_to_lens(const Scene& scene, const Vertex& qs, int channel,
                                    Sampler& sampler, RayCounters& counters, Vertex& lens,
                                    Point2& p_raster) const {
  if (!qs.is_connectible()) return RGB(0);
  auto wi = scene.camera->sample_Wi(qs.p(), sampler.get_2d());
  if (!wi || !(wi->pdf > 0) || !(wi->We > 0)) return RGB(0);
  p_raster = wi->p_raster;
  lens.type = VertexType::Camera;
  lens.si.p = wi->p_lens;
  lens.medium = scene.camera_medium;
  lens.beta = RGB(wi->We / wi->pdf);
  RGB L(0);
  if (qs.type == VertexType::Surface) {
    L = qs.beta * qs.f(lens, TransportMode::Importance) * abs_dot(wi->wi, qs.si.ns);
  } else if (qs.type == VertexType::Medium) {
    L = qs.beta * qs.f(lens, TransportMode::Importance);
  } else if (qs.on_surface()) {  // a point of an area light, seen directly
    L = qs.Le(scene, lens) * (abs_dot(wi->wi, qs.si.n) / qs.pdf_fwd);
  } else if (qs.light && qs.light->type() == LightType::DeltaPosition) {
    // A point or spot light: its intensity towards the lens.
    auto li = qs.light->sample_li(LightSampleContext{wi->p_lens, {}, {}}, Point2());
    if (li) L = li->L * (distance_squared(wi->p_lens, qs.p()) / qs.pdf_fwd);
  }
  L *= lens.beta;
  if (L.is_black()) return RGB(0);
  RGB r(1);
  L *= transmittance(scene, qs, lens, channel, r, counters);
  return L / (qs.r_u * r).average();
}

// Veach's eq. 10.9 with pbrt-v4's evaluation: the weight of strategy (s, t) is 1 / (1 + sum
// of p_i / p_s over the other strategies i that could have made the same path), each ratio
// a running product of reverse over forward vertex densities walking away from the
// connection. Zero densities (specular vertices, whose delta factors cancel) count as one,
// and strategies that would have to connect to a specular vertex or delta light drop out.
float BdptIntegrator::mis_weight(const Scene& scene, const std::vector<Vertex>& light,
                                 const std::vector<Vertex>& camera, const Vertex* sampled,
                                 int s, int t) const {
  if (s + t == 2) return 1;
  const Vertex* qs = s > 0 ? (s == 1 && sampled ? sampled : &light[s - 1]) : nullptr;
  const Vertex* pt = t == 1 && sampled ? sampled : &camera[t - 1];
  const Vertex* qs_minus = s > 1 ? &light[s - 2] : nullptr;
  const Vertex* pt_minus = t > 1 ? &camera[t - 2] : nullptr;

  // The densities of this strategy's path, with the connection's end points' reverse
  // densities (which the subpaths could not know) filled in.
  struct Density {
    float fwd, rev;
    bool delta;
  };
  std::vector<Density> cam(static_cast<size_t>(t)), lig(static_cast<size_t>(s));
  for (int i = 0; i < t; ++i) {
    const Vertex& v = i == t - 1 ? *pt : camera[i];
    cam[i] = {v.pdf_fwd, v.pdf_rev, v.delta};
  }
  for (int i = 0; i < s; ++i) {
    const Vertex& v = i == s - 1 ? *qs : light[i];
    lig[i] = {v.pdf_fwd, v.pdf_rev, v.delta};
  }
  cam[t - 1].delta = false;
  cam[t - 1].rev = qs ? qs->pdf(scene, qs_minus, *pt)
                      : pt->pdf_light_origin(scene, *pt_minus, *light_sampler_);
  if (pt_minus)
    cam[t - 2].rev = qs ? pt->pdf(scene, qs, *pt_minus) : pt->pdf_light(scene, *pt_minus);
  if (qs) {
    lig[s - 1].delta = false;
    lig[s - 1].rev = pt->pdf(scene, pt_minus, *qs);
  }
  if (qs_minus) lig[s - 2].rev = qs->pdf(scene, pt, *qs_minus);

  auto remap = [](float f) { return f != 0 ? f : 1.0f; };
  float sum = 0, ri = 1;
  for (int i = t - 1; i > 0; --i) {
    ri *= remap(cam[i].rev) / remap(cam[i].fwd);
    if (!cam[i].delta && !cam[i - 1].delta) sum += ri;
  }
  ri = 1;
  const bool delta_light = s > 0 && (s == 1 ? qs : &light[0])->is_delta_light();
  for (int i = s - 1; i >= 0; --i) {
    ri *= remap(lig[i].rev) / remap(lig[i].fwd);
    bool delta_before = i > 0 ? lig[i - 1].delta : delta_light;
    if (!lig[i].delta && !delta_before) sum += ri;
  }
  return 1 / (1 + sum);
}

void BdptIntegrator::trace_light_only(const Scene& scene, Sampler& sampler,
                                      ScratchBuffer& scratch, int channel,
                                      RayCounters& counters) const {
  std::vector<Vertex> light;
  light.reserve(size_t(s_.path.max_depth) + 1);
  light_subpath(scene, sampler, scratch, channel, light, counters);
  for (const Vertex& v : light) {
    Vertex lens;
    Point2 p_raster;
    RGB L = connect_to_lens(scene, v, channel, sampler, counters, lens, p_raster);
    if (!L.is_black() && is_valid_radiance(L)) scene.film->add_splat(p_raster, L);
  }
}

RGB BdptIntegrator::Li(const Scene& scene, const Ray& ray, Sampler& sampler,
                       ScratchBuffer& scratch, RayCounters& counters, FirstHit*) const {
  // The hero channel of both subpaths and their connections: a pure function of the camera
  // ray (as volpath's), so that images do not depend on the thread schedule.
  const int channel = std::min(2, int(3 * hash_float(ray.o, ray.d)));
  if (s_.light_tracing_only) {
    trace_light_only(scene, sampler, scratch, channel, counters);
    return RGB(0);  // the camera ray sees nothing itself: everything arrives as splats
  }
  std::vector<Vertex> camera, light;
  camera.reserve(size_t(s_.path.max_depth) + 2);
  light.reserve(size_t(s_.path.max_depth) + 1);
  camera_subpath(scene, ray, sampler, scratch, channel, camera, counters);
  light_subpath(scene, sampler, scratch, channel, light, counters);

  RGB L(0);
  const int nc = int(camera.size()), nl = int(light.size());
  for (int t = 1; t <= nc; ++t)
    for (int s = 0; s <= nl; ++s) {
      int depth = s + t - 2;
      if ((s == 1 && t == 1) || depth < 0 || depth > s_.path.max_depth) continue;
      Point2 p_raster;
      RGB contribution =
          connect(scene, light, camera, s, t, channel, sampler, counters, p_raster);
      if (t != 1) {
        L += contribution;
      } else if (!contribution.is_black() && is_valid_radiance(contribution)) {
        scene.film->add_splat(p_raster, contribution);
      }
    }
  return L;
}

std::vector<ParamSpec> bdpt_params() {
  std::vector<ParamSpec> params = path_tracer_params();
  params.push_back({"visualizestrategies", "bool", "false",
                    "pbrt-v4's images of each (s, t) strategy (not supported: must be false)"});
  params.push_back({"visualizeweights", "bool", "false",
                    "pbrt-v4's images of each strategy's MIS weights (not supported)"});
  return params;
}

const Registrar kRegistrar(
    integrator_registry(),
    PluginInfo{"", "bdpt",
               "Bidirectional path tracing: every camera/light subpath connection, MIS "
               "weighted; surfaces and media",
               bdpt_params()},
    [](const ParamDict& params, const IntegratorContext&) -> std::shared_ptr<Integrator> {
      BdptSettings s{read_path_settings(params), params.loc()};
      for (const char* name : {"visualizestrategies", "visualizeweights"})
        if (params.get_bool(name, false))
          throw_error(params.find(name)->loc, "'{}' is not supported by entropic's bdpt", name);
      return make_bdpt(std::move(s));
    });

}  // namespace

std::shared_ptr<Integrator> make_bdpt(BdptSettings settings) {
  return std::make_shared<BdptIntegrator>(std::move(settings));
}

}  // namespace entropic
