#include "radiosity/form_factor.h"

namespace entropic {

FormFactorSampler::FormFactorSampler(const PatchScene& scene, uint64_t seed)
    : scene_(scene), seed_(seed) {
  Bounds3 b = scene.bounds();
  float diagonal = b.min.x <= b.max.x ? length(b.max - b.min) : 1;
  min_distance2_ = sqr(1e-3f * diagonal);
}

float FormFactorSampler::kernel(const Point3& x, const Normal3& nx, const Point3& y,
                                const Normal3& ny, FormFactorSamples* out) const {
  Vec3 d = y - x;
  float r2 = length_squared(d);
  float cos_x = dot(nx, d), cos_y = -dot(ny, d);  // both times r
  if (!(cos_x > 0 && cos_y > 0)) return 0;
  if (r2 < min_distance2_) {
    ++out->singular;
    r2 = min_distance2_;
  }
  ++out->rays;
  if (scene_.occluded(x, nx, y, ny)) return 0;
  float len2 = length_squared(d);
  return cos_x * cos_y / (len2 * kPi * r2);
}

void FormFactorSampler::sample(const Element& receiver, const Element& source, int lines,
                               int points, FormFactorSamples* out) const {
  const std::vector<Patch>& patches = scene_.patches();
  const Normal3& nx = patches[receiver.patch].normal;
  const Normal3& ny = patches[source.patch].normal;
  // The same pair always draws the same points, whichever thread asks and whenever.
  PCG32 rng(hash_values({receiver.key(), source.key()}), seed_);
  out->F.clear();
  out->point_factors.clear();
  int receiver_points = points > 0 ? points : lines;
  int per_point = points > 0 ? lines : 1;
  for (int m = 0; m < receiver_points; ++m) {
    Point3 x = receiver.sample({rng.uniform(), rng.uniform()});
    double sum = 0;
    for (int k = 0; k < per_point; ++k) {
      Point3 y = source.sample({rng.uniform(), rng.uniform()});
      float f = kernel(x, nx, y, ny, out);
      out->F.push_back(f);
      sum += f;
    }
    if (points > 0) out->point_factors.push_back(float(source.area * sum / per_point));
  }
}

}  // namespace entropic
