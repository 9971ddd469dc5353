// "subsurface": pbrt-v4 renders it with a BSSRDF (photon beam diffusion) in volpath only.
// entropic renders it as what such a BSSRDF approximates: the material's surface is a
// (rough) dielectric boundary of index "eta", and the shape it is bound to is filled with a
// homogeneous medium of its coefficients (the builder puts it inside the shape's
// MediumInterface), so the media integrators (volpath, bdpt) follow light through it by a
// random walk. The plugin lives with the media because it makes one.
#include "materials/dielectric_material.h"
#include "materials/bump_map.h"
#include "materials/material_params.h"
#include "media/homogeneous.h"
#include "media/measured_media.h"
#include "media/subsurface_albedo.h"

namespace entropic {
namespace {

class SubsurfaceMaterial final : public Material {
 public:
  SubsurfaceMaterial(std::shared_ptr<const Material> boundary,
                     std::shared_ptr<const Medium> interior)
      : Material(boundary->uses_choice()),
        boundary_(std::move(boundary)),
        interior_(std::move(interior)) {}
  BSDF bsdf(const SurfaceInteraction& si, float u, ScratchBuffer& scratch) const override {
    return boundary_->bsdf(si, u, scratch);
  }
  std::shared_ptr<const Medium> interior() const override { return interior_; }

 private:
  std::shared_ptr<const Material> boundary_;
  std::shared_ptr<const Medium> interior_;
};

// pbrt-v4's default: whole milk's coefficients (mm^-1).
const RGB kDefaultSigmaA(0.0011f, 0.0024f, 0.014f);
const RGB kDefaultSigmaS(2.55f, 3.21f, 3.77f);

// A coefficient parameter's constant value: the interior is one homogeneous medium, so a
// texture cannot vary it over the surface.
RGB constant_coefficient(const ParamDict& params, const std::string& name) {
  const Parameter* p = params.find(name);
  if (p->type == ParamType::Texture)
    throw_error(p->loc, "subsurface's \"{}\" must be a constant: entropic fills the shape with "
                "one homogeneous medium, which a texture cannot vary", name);
  RGB v = *params.get_rgb(name);
  if (!(v.r >= 0 && v.g >= 0 && v.b >= 0))
    throw_error(p->loc, "subsurface's \"{}\" must not be negative", name);
  return v;
}

// An error at the first of `names` that is given: they do not go with `chosen`.
void reject(const ParamDict& params, const char* chosen, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (const Parameter* p = params.find(n))
      throw_error(p->loc, "subsurface takes \"{}\" or \"{}\", not both", chosen, n);
}

// The interior's coefficients in pbrt-v4's order of precedence: a measured medium by "name",
// or "sigma_a" and "sigma_s", or "reflectance" with "mfp" (the dipole's inversion), or whole
// milk; all times "scale" (the coefficients are per mm; "scale" converts to scene units).
Coefficients interior_coefficients(const ParamDict& params, float eta) {
  float scale = params.get_float("scale", 1);
  if (!(scale > 0))
    throw_error(params.find("scale")->loc, "subsurface's \"scale\" must be positive");
  float g = read_g(params);
  if (const Parameter* name = params.find("name")) {
    reject(params, "name", {"sigma_a", "sigma_s", "reflectance", "mfp"});
    std::string medium = params.get_string("name", "");
    const MeasuredMedium* m = find_measured_medium(medium);
    if (!m)
      throw_error(name->loc, "unknown measured medium '{}'; available: {}", medium,
                  measured_medium_names());
    // The tables give reduced scattering coefficients, which take g = 0 (as pbrt-v4 does).
    if (g != 0)
      warn(params.find("g")->loc, "\"g\" is ignored with a named medium: its coefficients are "
           "reduced scattering coefficients, for g = 0");
    return {m->sigma_a * scale, m->sigma_s * scale, 0};
  }
  const Parameter* sigma_a = params.find("sigma_a");
  const Parameter* sigma_s = params.find("sigma_s");
  if (sigma_a || sigma_s) {
    if (!sigma_a || !sigma_s)
      throw_error((sigma_a ? sigma_a : sigma_s)->loc,
                  "subsurface takes \"sigma_a\" and \"sigma_s\" together, not only \"{}\"",
                  sigma_a ? "sigma_a" : "sigma_s");
    reject(params, "sigma_a", {"reflectance", "mfp"});
    return {constant_coefficient(params, "sigma_a") * scale,
            constant_coefficient(params, "sigma_s") * scale, g};
  }
  if (params.find("reflectance")) {
    RGB reflectance = clamp(constant_coefficient(params, "reflectance"), 0, 1);
    RGB mfp = params.find("mfp") ? constant_coefficient(params, "mfp") : RGB(1);
    if (!(mfp.r > 0 && mfp.g > 0 && mfp.b > 0))
      throw_error(params.find("mfp")->loc, "subsurface's \"mfp\" must be positive");
    // pbrt-v4 scales the mean free path by "scale" too (not by its inverse).
    return coefficients_from_reflectance(reflectance, mfp * scale, eta, g);
  }
  if (const Parameter* mfp = params.find("mfp"))
    throw_error(mfp->loc, "subsurface's \"mfp\" goes with \"reflectance\", which is not given");
  return {kDefaultSigmaA * scale, kDefaultSigmaS * scale, g};
}

const Registrar kRegistrar(
    material_registry(),
    PluginInfo{
        "", "subsurface",
        "Dielectric boundary around a homogeneous scattering interior (pbrt-v4's BSSRDF "
        "material, rendered by volpath and bdpt as volumetric scattering)",
        concat_specs(
            concat_specs(
                {eta_param_spec("eta", 1.33f),
                 {"g", "float", "0", "Henyey-Greenstein asymmetry of the interior in (-1, 1)"},
                 {"name", "string", "",
                  "a measured medium (as homogeneous's \"preset\"), instead of the coefficients"},
                 {"sigma_a", "spectrum", "0.0011 0.0024 0.014",
                  "absorption coefficient in mm^-1 (default, with sigma_s: whole milk)"},
                 {"sigma_s", "spectrum", "2.55 3.21 3.77", "scattering coefficient in mm^-1"},
                 {"reflectance", "spectrum", "",
                  "diffuse reflectance, instead of sigma_a and sigma_s (inverted through the "
                  "dipole's Rd)"},
                 {"mfp", "spectrum", "1 1 1", "mean free path 1 / sigma_t in mm, with reflectance"},
                 {"scale", "float", "1",
                  "multiplies the coefficients (and, as in pbrt-v4, the mean free path)"}},
                RoughnessParams::param_specs()),
            bump_param_specs())},
    [](const ParamDict& params, const MaterialContext& ctx) -> std::shared_ptr<const Material> {
      float eta = read_eta(params, "eta", 1.33f);
      auto interior = make_homogeneous_medium(interior_coefficients(params, eta), RGB(0));
      return std::make_shared<SubsurfaceMaterial>(make_dielectric_material(params, ctx, eta),
                                                  std::move(interior));
    });

}  // namespace
}  // namespace entropic
