#include "builder/build.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "cameras/motion_camera.h"
#include "core/animated_transform.h"
#include "core/memory.h"
#include "materials/albedo.h"
#include "media/medium.h"
#include "shapes/moving_mesh_geometry.h"
#include "shapes/shape.h"
#include "textures/texture.h"

namespace entropic {

namespace {

constexpr const char* kDefaultCamera = "perspective";
constexpr const char* kDefaultFilter = "gaussian";
constexpr const char* kDefaultFilm = "rgb";
constexpr const char* kDefaultMaterial = "diffuse";

std::string name_or(const SceneEntity& e, const char* def) {
  return e.name.empty() ? def : e.name;
}

// Materials by reference, created on first use so that "mix" can name materials defined in
// any order; a material that (indirectly) mixes itself is an error.
class MaterialTable {
 public:
  MaterialTable(const SceneDescription& d, const NamedTextures& textures)
      : description_(d), textures_(textures) {
    context_.textures = &textures_;
    context_.search_directory = d.search_directory;
    context_.named_material = [this](const std::string& name, const FileLoc& loc) {
      return named(name, loc);
    };
  }

  std::shared_ptr<const Material> named(const std::string& name, const FileLoc& loc) {
    if (auto it = named_.find(name); it != named_.end()) return it->second;
    auto entity = description_.named_materials.find(name);
    if (entity == description_.named_materials.end())
      throw_error(loc, "named material '{}' is not defined", name);
    if (!in_progress_.insert(name).second)
      throw_error(loc, "named material '{}' refers to itself", name);
    const MaterialEntity& e = entity->second;
    auto m = material_registry().create(e.name, e.params, context_, e.loc);
    in_progress_.erase(name);
    named_[name] = m;
    return m;
  }

  std::shared_ptr<const Material> resolve(const MaterialRef& ref) {
    if (ref.index >= 0) {
      auto& slot = anonymous_[ref.index];
      if (!slot) {
        const MaterialEntity& e = description_.materials.at(ref.index);
        slot = material_registry().create(e.name, e.params, context_, e.loc);
      }
      return slot;
    }
    if (!ref.named.empty()) return named(ref.named, ref.loc);
    if (!default_)
      default_ = material_registry().create(kDefaultMaterial, ParamDict(), context_, FileLoc{});
    return default_;
  }

  // Every Material and MakeNamedMaterial of the scene, used or not, so that an error in any
  // of them is reported when the scene loads (as pbrt-v4 does), not when a shape first uses it.
  void create_all() {
    for (size_t i = 0; i < description_.materials.size(); ++i) resolve(MaterialRef{int(i), {}, {}});
    for (const auto& [name, e] : description_.named_materials) named(name, e.loc);
  }

  // What a shape's surface uses: the material, or with --diffuse-only its diffuse version.
  std::shared_ptr<const Material> for_shape(const MaterialRef& ref) {
    std::shared_ptr<const Material> m = resolve(ref);
    if (!description_.diffuse_only) return m;
    auto& slot = diffuse_[m.get()];
    if (!slot) slot = diffuse_version(m);
    return slot;
  }

  std::vector<std::shared_ptr<const Material>> all() const {
    std::vector<std::shared_ptr<const Material>> r;
    for (const auto& [i, m] : anonymous_) r.push_back(m);
    for (const auto& [n, m] : named_) r.push_back(m);
    if (default_) r.push_back(default_);
    for (const auto& [original, m] : diffuse_) r.push_back(m);
    return r;
  }

 private:
  const SceneDescription& description_;
  const NamedTextures& textures_;
  MaterialContext context_;
  std::map<int, std::shared_ptr<const Material>> anonymous_;
  std::map<std::string, std::shared_ptr<const Material>> named_;
  std::set<std::string> in_progress_;
  std::shared_ptr<const Material> default_;
  std::map<const Material*, std::shared_ptr<const Material>> diffuse_;
};

NamedTextures create_textures(const SceneDescription& d) {
  NamedTextures named;
  for (const TextureEntity& t : d.textures) {
    TextureContext ctx{t.is_float ? TextureType::Float : TextureType::Spectrum, t.object_to_world,
                       &named, d.search_directory};
    auto texture = texture_registry().create(t.name, t.params, ctx, t.loc);
    auto& table = t.is_float ? named.float_textures : named.spectrum_textures;
    if (table.count(t.texture_name))
      warn(t.loc, "texture '{}' redefined; the new definition replaces the old", t.texture_name);
    table[t.texture_name] = texture;
  }
  return named;
}

// A shape's "alpha": null where it is opaque (absent, or a constant of at least 1).
std::shared_ptr<const Texture> shape_alpha(const ShapeEntity& s, const NamedTextures& textures) {
  if (!s.params.find("alpha")) return nullptr;
  auto alpha = get_float_texture(s.params, "alpha", 1, textures);
  if (alpha->is_constant() && alpha->evaluate_float({}) >= 1) return nullptr;
  return alpha;
}

// The time steps of an animated transform (AnimatedTransform::poses), with an error at `loc`
// where it is singular on the way.
std::vector<Transform> motion_poses(const Transform& start, const Transform& end,
                                    const FileLoc& loc) {
  try {
    return AnimatedTransform(start, end).poses();
  } catch (const std::invalid_argument&) {
    throw_error(loc, "the animated transform is singular during the shutter (a scale passes "
                "through zero)");
  }
}

// Where moving analytic shapes go: each into an instance of its own (InstancePlacement with
// named = false), placed by the time steps of its transform as moving ObjectInstances are.
// Null inside ObjectBegin, whose shapes move with their instance only.
struct PrivateInstances {
  std::map<std::string, std::vector<Primitive>>* definitions;
  std::vector<InstancePlacement>* placements;
};

// A shape under an animated transform, as its time-step poses (pbrt-v4's interpolation:
// rotations along the arc): triangle meshes become moving meshes (in `world`); other geometry
// (spheres, disks, curves, bilinear patches) is made again in its own space (in `local`), to be
// moved whole as an instance by the poses; without `instanced`, it keeps its start (a warning).
struct MovingGeometry {
  std::vector<std::shared_ptr<Geometry>> world, local;
  std::vector<Transform> poses;
};
MovingGeometry moving(const ShapeEntity& s, ShapeContext ctx,
                      std::vector<std::shared_ptr<Geometry>> start, bool instanced) {
  MovingGeometry m;
  m.poses = motion_poses(s.object_to_world, s.object_to_world_end, s.loc);
  bool meshes = std::any_of(start.begin(), start.end(), [](const auto& g) { return g->mesh(); });
  std::vector<std::vector<std::shared_ptr<Geometry>>> steps{start};
  for (size_t k = 1; meshes && k < m.poses.size(); ++k) {
    ctx.object_to_world = m.poses[k];
    steps.push_back(shape_registry().create(s.name, s.params, ctx, s.loc));
  }
  std::vector<std::shared_ptr<Geometry>> local;
  if (instanced && !std::all_of(start.begin(), start.end(), [](const auto& g) { return g->mesh(); })) {
    ctx.object_to_world = Transform();
    local = shape_registry().create(s.name, s.params, ctx, s.loc);
  }
  bool warned = false;
  for (size_t i = 0; i < start.size(); ++i) {
    if (start[i]->mesh()) {
      std::vector<std::shared_ptr<const Geometry>> poses;
      for (const auto& step : steps) poses.push_back(step.at(i));
      m.world.push_back(std::make_shared<MovingMeshGeometry>(std::move(poses)));
    } else if (i < local.size()) {
      m.local.push_back(local[i]);
    } else {
      m.world.push_back(start[i]);
      if (!warned)
        warn(s.loc, "animated transforms inside ObjectBegin move only triangle meshes: this {} "
                    "keeps its start transform", s.name);
      warned = true;
    }
  }
  return m;
}

// Every MakeNamedMedium of the scene, used or not (so that errors show when it loads).
class MediumTable {
 public:
  explicit MediumTable(const SceneDescription& d) {
    for (const auto& [name, e] : d.media)
      media_[name] = medium_registry().create(
          e.name, e.params, MediumContext{e.medium_to_world, d.search_directory}, e.loc);
  }
  const Medium* find(const MediumRef& ref) const {
    return ref.name.empty() ? nullptr : media_.at(ref.name).get();
  }

  // The media on the sides of shape `s` with `material`: those of its MediumInterface, but
  // a material with an interior ("subsurface") fills the inside. The MediumInterface may then
  // name an interior only if it is the exterior too (a shape that bounds no medium, as every
  // shape in a fog): a different one would give the shape two interiors, an error.
  MediumInterface for_shape(const ShapeEntity& s, const Material& material) {
    MediumInterface sides{find(s.inside_medium), find(s.outside_medium)};
    std::shared_ptr<const Medium> interior = material.interior();
    if (!interior) return sides;
    if (sides.inside && sides.is_transition())
      throw_error(s.loc, "the shape's \"subsurface\" material fills it with a medium, but its "
                  "MediumInterface (at {}) gives it the interior '{}' too; leave the interior "
                  "empty or the same as the exterior",
                  s.inside_medium.loc.to_string(), s.inside_medium.name);
    sides.inside = interior.get();
    if (implied_.empty()) first_implied_ = s.loc;
    if (std::find(implied_.begin(), implied_.end(), interior) == implied_.end())
      implied_.push_back(std::move(interior));
    return sides;
  }
  // Where the first shape filled by its material was (nullopt: none is).
  std::optional<FileLoc> first_implied() const {
    return implied_.empty() ? std::nullopt : std::optional<FileLoc>(first_implied_);
  }

  // The named media and the interiors shapes use.
  std::vector<std::shared_ptr<const Medium>> all() const {
    std::vector<std::shared_ptr<const Medium>> r;
    for (const auto& [name, m] : media_) r.push_back(m);
    r.insert(r.end(), implied_.begin(), implied_.end());
    return r;
  }

 private:
  std::map<std::string, std::shared_ptr<const Medium>> media_;
  std::vector<std::shared_ptr<const Medium>> implied_;
  FileLoc first_implied_;
};

// Creates a shape's geometries and, for emitters, one area light per primitive.
void add_shape(const SceneDescription& d, const ShapeEntity& s, const NamedTextures& textures,
               MaterialTable& materials, MediumTable& media, std::vector<Primitive>& out,
               std::vector<std::shared_ptr<Light>>* lights, bool* any_moving,
               const PrivateInstances* private_instances = nullptr) {
  ShapeContext ctx{s.object_to_world, s.reverse_orientation, d.search_directory, s.loc};
  bool one_sided = shape_is_one_sided(s.params);
  std::shared_ptr<const Texture> alpha = shape_alpha(s, textures);
  auto geometries = shape_registry().create(s.name, s.params, ctx, s.loc);
  auto material = materials.for_shape(s.material);
  const MediumInterface shape_media = media.for_shape(s, *material);
  auto primitive = [&](std::shared_ptr<Geometry> g) {
    return Primitive{g,     material.get(),       {},    one_sided,   alpha,
                     material->has_bsdf(), s.loc, shape_media, s.group};
  };
  if (!(s.object_to_world.matrix() == s.object_to_world_end.matrix())) {
    if (s.area_light >= 0 && lights)
      throw_error(s.loc, "area lights under an animated transform are not supported");
    MovingGeometry m = moving(s, ctx, std::move(geometries), private_instances != nullptr);
    geometries = std::move(m.world);
    for (const auto& g : geometries) *any_moving |= !g->motion_steps().empty();
    if (!m.local.empty()) {
      // A name distinct from every ObjectBegin's.
      std::string name = fmt::format("moving shape {}", private_instances->placements->size());
      while (d.instances.count(name)) name += "'";
      auto& prims = (*private_instances->definitions)[name];
      for (auto& g : m.local) prims.push_back(primitive(g));
      private_instances->placements->push_back({name, m.poses.front(), m.poses, false});
      *any_moving = true;
    }
  }
  for (auto& g : geometries) {
    Primitive prim = primitive(g);
    if (s.area_light >= 0 && lights) {
      if (g->curves())  // pbrt-v4 cannot sample curves for lights either
        throw_error(s.loc, "curves cannot be area lights");
      const SceneEntity& al = d.area_lights.at(s.area_light);
      float area = g->total_area();
      for (size_t i = 0; i < g->primitive_count(); ++i) {
        AreaLightContext actx{g, int(i), s.object_to_world, d.search_directory, alpha, area};
        auto light = area_light_registry().create(al.name, al.params, actx, al.loc);
        light->set_media(shape_media);
        prim.area_lights.push_back(light.get());
        lights->push_back(std::move(light));
      }
    }
    out.push_back(std::move(prim));
  }
}

}  // namespace

BuiltScene build_scene(const SceneDescription& d) {
  BuiltScene built;
  Scene& scene = built.scene;

  NamedTextures textures = create_textures(d);
  MaterialTable materials(d, textures);
  materials.create_all();
  MediumTable media(d);

  std::vector<Primitive> world;
  bool any_moving = false;
  // Moving analytic shapes' own instances, joined to the ObjectInstances below.
  std::map<std::string, std::vector<Primitive>> moving_shapes;
  std::vector<InstancePlacement> moving_placements;
  PrivateInstances private_instances{&moving_shapes, &moving_placements};
  for (const ShapeEntity& s : d.shapes)
    add_shape(d, s, textures, materials, media, world, &scene.lights, &any_moving,
              &private_instances);

  std::map<std::string, std::vector<Primitive>> instances;
  for (const auto& [name, def] : d.instances) {
    auto& prims = instances[name];
    for (const ShapeEntity& s : def.shapes) {
      if (s.area_light >= 0)
        warn(s.loc, "area lights inside ObjectBegin are not supported; the shape does not emit");
      add_shape(d, s, textures, materials, media, prims, nullptr, &any_moving);
    }
  }
  std::vector<InstancePlacement> placements;
  for (const InstanceUse& use : d.instance_uses) {
    if (!instances.count(use.name)) throw_error(use.loc, "object '{}' is not defined", use.name);
    InstancePlacement placement{use.name, use.instance_to_world, {}};
    if (!(use.instance_to_world.matrix() == use.instance_to_world_end.matrix())) {
      placement.steps = motion_poses(use.instance_to_world, use.instance_to_world_end, use.loc);
      any_moving = true;
    }
    placements.push_back(std::move(placement));
  }
  for (auto& [name, prims] : moving_shapes) instances[name] = std::move(prims);
  for (InstancePlacement& p : moving_placements) placements.push_back(std::move(p));

  if (d.shapes.empty() && d.instance_uses.empty() && d.lights.empty())
    warn(d.world_begin, "the scene has no shapes and no lights: the image will be black");
  for (const LightEntity& l : d.lights) {
    scene.lights.push_back(light_registry().create(
        l.name, l.params, LightContext{l.light_to_world, d.search_directory}, l.loc));
    // Point and spot lights stand in a medium; distant and infinite ones send their light
    // from outside the scene, in vacuum (as pbrt-v4 gives them no medium).
    Light& light = *scene.lights.back();
    if (light.type() == LightType::DeltaPosition)
      light.set_media(MediumInterface{nullptr, media.find(l.medium)});
  }

  // Embree reports its own failures (its allocations included) as std::runtime_error.
  std::string what = fmt::format("building the ray-tracing structure of {} shapes and {} "
                                 "object instances", world.size(), placements.size());
  try {
    scene.geometry = reporting_out_of_memory(d.world_begin, what, [&] {
      return std::make_unique<EmbreeScene>(std::move(world), std::move(instances),
                                           std::move(placements));
    });
  } catch (const SceneError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw_error(d.world_begin, "{} failed: {}", what, e.what());
  }
  scene.materials = materials.all();
  scene.media = media.all();
  scene.camera_medium = media.find(d.camera.medium);
  for (auto& light : scene.lights) {
    light->preprocess(scene.bounds());
    if (light->type() == LightType::Infinite) scene.infinite_lights.push_back(light.get());
  }

  scene.filter = filter_registry().create(name_or(d.filter, kDefaultFilter), d.filter.params,
                                          FilterContext{}, d.filter.loc);
  scene.film = film_registry().create(name_or(d.film, kDefaultFilm), d.film.params,
                                      FilmContext{scene.filter}, d.film.loc);
  // In an animated scene the camera samples ray times (MotionCamera); a moving one places its
  // camera-space rays itself, so the plugin gets the identity.
  const CameraEntity& c = d.camera;
  bool camera_moves = !(c.camera_to_world.matrix() == c.camera_to_world_end.matrix());
  scene.animated = camera_moves || any_moving;
  scene.camera = camera_registry().create(
      name_or(c, kDefaultCamera), c.params,
      CameraContext{camera_moves ? Transform() : c.camera_to_world,
                    scene.film->full_resolution(), scene.film->settings().diagonal_mm,
                    d.search_directory},
      c.loc);
  if (scene.animated) {
    Shutter shutter{c.params.get_float("shutteropen", 0), c.params.get_float("shutterclose", 1)};
    scene.camera = std::make_shared<MotionCamera>(
        scene.camera, shutter, TransformTimes{d.transform_start_time, d.transform_end_time},
        camera_moves ? c.camera_to_world : Transform(),
        camera_moves ? c.camera_to_world_end : Transform());
  }
  scene.sampler = sampler_registry().create(name_or(d.sampler, kDefaultSampler), d.sampler.params,
                                            SamplerContext{scene.film->full_resolution()},
                                            d.sampler.loc);
  std::optional<FileLoc> filled_shape = media.first_implied();
  const char* default_integrator =
      d.media.empty() && !filled_shape ? kDefaultIntegrator : kDefaultMediaIntegrator;
  built.integrator = integrator_registry().create(name_or(d.integrator, default_integrator),
                                                  d.integrator.params, IntegratorContext{},
                                                  d.integrator.loc);
  if (!built.integrator->renders_media()) {
    if (!d.media.empty())
      warn(d.media.begin()->second.loc,
           "integrator '{}' does not render participating media; \"volpath\" does",
           name_or(d.integrator, default_integrator));
    if (filled_shape)
      warn(*filled_shape,
           "integrator '{}' renders only the dielectric boundary of \"subsurface\" materials; "
           "\"volpath\" and \"bdpt\" render the medium inside",
           name_or(d.integrator, default_integrator));
  }
  return built;
}

}  // namespace entropic
