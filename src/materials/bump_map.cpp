#include "materials/bump_map.h"

#include <cmath>

#include "materials/material_params.h"

namespace entropic {

namespace {

constexpr float kDifferenceStep = 0.0005f;

class BumpMappedMaterial final : public Material {
 public:
  BumpMappedMaterial(std::shared_ptr<const Material> inner,
                     std::shared_ptr<const Texture> displacement,
                     std::shared_ptr<const Texture> normal_map)
      : Material(inner->uses_choice()), inner_(std::move(inner)),
        displacement_(std::move(displacement)), normal_map_(std::move(normal_map)) {}

  BSDF bsdf(const SurfaceInteraction& si, float u, ScratchBuffer& scratch) const override {
    SurfaceInteraction tilted = si;
    set_shading_tangents(&tilted, normal_map_ ? normal_map(*normal_map_, si)
                                              : bump_map(*displacement_, si));
    return inner_->bsdf(tilted, u, scratch);
  }
  bool has_bsdf() const override { return inner_->has_bsdf(); }

 private:
  std::shared_ptr<const Material> inner_;
  std::shared_ptr<const Texture> displacement_, normal_map_;
};

}  // namespace

ShadingTangents bump_map(const Texture& displacement, const SurfaceInteraction& si) {
  TextureEvalContext ctx = texture_eval_context(si);
  float d = displacement.evaluate_float(ctx);
  TextureEvalContext shifted = ctx;
  shifted.p = si.p + si.dpdu * kDifferenceStep;
  shifted.uv = si.uv + Vec2(kDifferenceStep, 0);
  float du = displacement.evaluate_float(shifted);
  shifted.p = si.p + si.dpdv * kDifferenceStep;
  shifted.uv = si.uv + Vec2(0, kDifferenceStep);
  float dv = displacement.evaluate_float(shifted);
  return {si.dpdu + si.ns * ((du - d) / kDifferenceStep) + si.dndu * d,
          si.dpdv + si.ns * ((dv - d) / kDifferenceStep) + si.dndv * d};
}

ShadingTangents normal_map(const Texture& map, const SurfaceInteraction& si) {
  RGB texel = map.evaluate(texture_eval_context(si));
  Vec3 local = normalize(Vec3(2 * texel.r - 1, 2 * texel.g - 1, 2 * texel.b - 1));
  Frame frame = Frame::from_xz(si.dpdu, si.ns);
  Normal3 ns = frame.from_local(local);
  float ulen = length(si.dpdu), vlen = length(si.dpdv);
  Vec3 dpdu = normalize(si.dpdu - ns * dot(ns, si.dpdu)) * ulen;
  Vec3 dpdv = normalize(cross(ns, dpdu)) * vlen;
  return {dpdu, dpdv};
}

void set_shading_tangents(SurfaceInteraction* si, const ShadingTangents& t) {
  Normal3 ns = cross(t.dpdu, t.dpdv);
  float len2 = length_squared(ns);
  if (!(len2 > 0) || !std::isfinite(len2)) return;
  si->ns = face_forward(normalize(ns), si->n);
  si->dpdu = t.dpdu;
  si->dpdv = t.dpdv;
}

std::vector<ParamSpec> bump_param_specs() {
  return {{"displacement", "float texture", "", "bump map: offset along the shading normal"},
          {"normalmap", "string", "",
           "normal map image (tangent-space normals as RGB, read linearly)"}};
}

std::shared_ptr<const Material> with_bump_map(const ParamDict& params, const MaterialContext& ctx,
                                              std::shared_ptr<const Material> material) {
  std::shared_ptr<const Texture> displacement =
      find_float_texture(params, "displacement", textures_of(ctx));
  std::shared_ptr<const Texture> normals;
  if (const Parameter* file = params.find("normalmap")) {
    // An imagemap texture of the file, decoded linearly, does the lookup at (u, 1 - v).
    std::vector<Parameter> image_params{
        Parameter{ParamType::String, "filename", {}, {params.get_string("normalmap", "")}, {},
                  file->loc},
        Parameter{ParamType::String, "encoding", {}, {"linear"}, {}, file->loc}};
    TextureContext texture_ctx{TextureType::Spectrum, Transform(), nullptr, ctx.search_directory};
    normals = texture_registry().create("imagemap", ParamDict(std::move(image_params), file->loc),
                                        texture_ctx, file->loc);
    if (displacement)
      warn(params.find("displacement")->loc,
           "\"displacement\" is ignored: the material's \"normalmap\" perturbs its normals");
  }
  if (!displacement && !normals) return material;
  return std::make_shared<BumpMappedMaterial>(std::move(material), std::move(displacement),
                                              std::move(normals));
}

}  // namespace entropic
