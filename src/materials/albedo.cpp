#include "materials/albedo.h"

#include "materials/diffuse_bxdf.h"

namespace entropic {

namespace {

class AlbedoDiffuseMaterial final : public Material {
 public:
  explicit AlbedoDiffuseMaterial(const RGB& albedo) : albedo_(albedo) {}
  BSDF bsdf(const SurfaceInteraction& si, float, ScratchBuffer& scratch) const override {
    return BSDF(si.ns, si.dpdu, scratch.alloc<DiffuseBxDF>(albedo_));
  }

 private:
  RGB albedo_;
};

// A point with the normal along +z and mid-range texture coordinates.
SurfaceInteraction canonical_point() {
  SurfaceInteraction si;
  si.n = si.ns = Normal3(0, 0, 1);
  si.dpdu = Vec3(1, 0, 0);
  si.uv = Point2(0.5f, 0.5f);
  si.wo = si.n;
  return si;
}

}  // namespace

bool is_purely_diffuse(unsigned flags) { return flags == 0 || flags == (kReflection | kDiffuse); }

RGB hemispherical_albedo(const Material& material, SurfaceInteraction si, const Vec3& wo,
                         ScratchBuffer& scratch) {
  si.wo = wo;
  scratch.reset();
  BSDF first = material.bsdf(si, 0.5f, scratch);
  if (!first) return RGB(0);
  int strata = is_purely_diffuse(first.flags()) && !material.uses_choice() ? 1 : 8;
  RGB sum(0);
  for (int i = 0; i < strata; ++i)
    for (int j = 0; j < strata; ++j) {
      scratch.reset();
      float u_choice = (i * strata + j + 0.5f) / float(strata * strata);
      BSDF bsdf = material.bsdf(si, u_choice, scratch);
      Point2 u((i + 0.5f) / strata, (j + 0.5f) / strata);
      auto bs = bsdf.sample_f(wo, u_choice, u);
      if (!bs || bs->pdf == 0 || dot(bs->wi, si.n) * dot(wo, si.n) <= 0) continue;
      sum += bs->f * (abs_dot(bs->wi, si.ns) / bs->pdf);
    }
  return clamp_zero(sum / float(strata * strata));
}

std::shared_ptr<const Material> diffuse_version(std::shared_ptr<const Material> material) {
  ScratchBuffer scratch;
  SurfaceInteraction si = canonical_point();
  BSDF bsdf = material->bsdf(si, 0.5f, scratch);
  if (!bsdf || (is_purely_diffuse(bsdf.flags()) && !material->uses_choice())) return material;
  return std::make_shared<AlbedoDiffuseMaterial>(hemispherical_albedo(*material, si, si.n, scratch));
}

}  // namespace entropic
