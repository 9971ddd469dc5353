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

namespace {

// f cos / pdf of one sample, or nullopt when it does not reflect to wo's side.
std::optional<RGB> sample_weight(const BSDF& bsdf, const SurfaceInteraction& si, const Vec3& wo,
                                 float u_choice, Point2 u) {
  auto bs = bsdf.sample_f(wo, u_choice, u);
  if (!bs || bs->pdf == 0 || dot(bs->wi, si.n) * dot(wo, si.n) <= 0) return std::nullopt;
  return bs->f * (abs_dot(bs->wi, si.ns) / bs->pdf);
}

}  // namespace

std::optional<RGB> lambertian_reflectance(const Material& material, SurfaceInteraction si,
                                          const Vec3& wo, ScratchBuffer& scratch) {
  if (material.uses_choice()) return std::nullopt;
  si.wo = wo;
  scratch.reset();
  BSDF bsdf = material.bsdf(si, 0.5f, scratch);
  if (!bsdf) return std::nullopt;
  if (bsdf.flags() == 0) return RGB(0);
  if (!is_purely_diffuse(bsdf.flags())) return std::nullopt;
  // Flags alone do not tell (a layered BSDF may call itself diffuse): a Lambertian one weighs
  // every sample the same.
  auto a = sample_weight(bsdf, si, wo, 0.5f, {0.3f, 0.6f});
  auto b = sample_weight(bsdf, si, wo, 0.5f, {0.8f, 0.15f});
  if (!a || !b) return std::nullopt;
  for (int c = 0; c < 3; ++c)
    if (std::abs((*a)[c] - (*b)[c]) > 1e-5f * std::max(1e-3f, (*a)[c])) return std::nullopt;
  return *a;
}

RGB hemispherical_albedo(const Material& material, SurfaceInteraction si, const Vec3& wo,
                         ScratchBuffer& scratch) {
  if (auto r = lambertian_reflectance(material, si, wo, scratch)) return *r;
  constexpr int kStrata = 8;
  si.wo = wo;
  RGB sum(0);
  for (int i = 0; i < kStrata; ++i)
    for (int j = 0; j < kStrata; ++j) {
      scratch.reset();
      float u_choice = (i * kStrata + j + 0.5f) / float(kStrata * kStrata);
      BSDF bsdf = material.bsdf(si, u_choice, scratch);
      if (!bsdf) return RGB(0);
      Point2 u((i + 0.5f) / kStrata, (j + 0.5f) / kStrata);
      if (auto w = sample_weight(bsdf, si, wo, u_choice, u)) sum += *w;
    }
  return clamp_zero(sum / float(kStrata * kStrata));
}

std::shared_ptr<const Material> diffuse_version(std::shared_ptr<const Material> material) {
  if (!material->has_bsdf()) return material;  // "interface": light passes, as before
  ScratchBuffer scratch;
  SurfaceInteraction si = canonical_point();
  if (lambertian_reflectance(*material, si, si.n, scratch)) return material;
  return std::make_shared<AlbedoDiffuseMaterial>(hemispherical_albedo(*material, si, si.n, scratch));
}

}  // namespace entropic
