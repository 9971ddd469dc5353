#include "radiosity/form_factor.h"

#include <array>
#include <numeric>

namespace entropic {

FormFactorSampler::FormFactorSampler(const PatchScene& scene, uint64_t seed)
    : scene_(scene), seed_(seed) {
  Bounds3 b = scene.bounds();
  float diagonal = b.min.x <= b.max.x ? length(b.max - b.min) : 1;
  min_distance2_ = sqr(1e-3f * diagonal);
}

bool FormFactorSamples::assume_partly_visible() {
  bool blocked = true, facing = false;
  for (size_t k = 0; k < F.size(); ++k) {
    blocked &= F[k] == 0;
    facing |= unoccluded[k] > 0;
  }
  if (!(blocked && facing)) return false;
  float visible = 1.0f / float(F.size() + 2);
  for (size_t k = 0; k < F.size(); ++k) F[k] = unoccluded[k] * visible;
  for (size_t m = 0; m < point_factors.size(); ++m) {
    double sum = 0;
    for (int k = 0; k < lines_per_point; ++k) sum += F[m * lines_per_point + k];
    point_factors[m] = float(source_area * sum / lines_per_point);
  }
  return true;
}

float FormFactorSampler::unoccluded_kernel(const SurfacePoint& x, const SurfacePoint& y,
                                           FormFactorSamples* out) const {
  Vec3 d = y.p - x.p;
  // Both times r.
  float cos_x = x.in_cluster ? std::abs(dot(x.n, d)) : dot(x.n, d);
  float cos_y = y.in_cluster ? std::abs(dot(y.n, d)) : -dot(y.n, d);
  if (!(cos_x > 0 && cos_y > 0)) return 0;
  // The cosines' r^2 is the true one (their ratio stays <= 1); the kernel's is bounded below.
  float len2 = length_squared(d);
  float r2 = len2;
  if (r2 < min_distance2_) {
    ++out->singular;
    r2 = min_distance2_;
  }
  return cos_x * cos_y / (len2 * kPi * r2);
}

SurfacePoint ElementPoints::at(Point2 u) const { return {element_.sample(u), normal_, &element_}; }

float FormFactorSampler::point_to_element(const SurfacePoint& x, const Element& e,
                                          const Normal3& n_e) {
  // Facing x by more than rounding: an element in x's own plane (a back twin, a coplanar
  // neighbour) would otherwise give Lambert's degenerate 1 or 0 by the sign of an error.
  float tolerance = 1e-4f * std::max(1.0f, max_component(abs(x.p)));
  if (!(dot(n_e, x.p - e.corners[0]) > tolerance)) return 0;
  // The corners relative to x, clipped to x's front half-space (Sutherland-Hodgman; at most
  // two corners per edge, also where rounding makes a corner flicker across the plane).
  std::array<Vec3, 8> a;
  int m = 0;
  for (int i = 0; i < e.corner_count; ++i) {
    Vec3 cur = e.corners[i] - x.p, next = e.corners[(i + 1) % e.corner_count] - x.p;
    float dc = dot(x.n, cur), dn = dot(x.n, next);
    if (dc > 0) a[m++] = cur;
    if ((dc > 0) != (dn > 0)) a[m++] = cur + (next - cur) * (dc / (dc - dn));
  }
  if (m < 3) return 0;
  // Each edge subtends gamma_i and contributes gamma_i cos(n_x, edge plane normal).
  double sum = 0;
  for (int i = 0; i < m; ++i) {
    const Vec3 &u = a[i], &v = a[(i + 1) % m];
    Vec3 c = cross(u, v);
    float lc = length(c);
    if (!(lc > 0)) continue;
    // The angle by atan2, accurate also for the small angles of distant elements.
    sum += std::atan2(double(lc), double(dot(u, v))) * dot(x.n, c) / lc;
  }
  return float(std::abs(sum) / (2 * kPi));
}

double FormFactorSampler::transfer(const PointSource& receiver, const PointSource& source,
                                   int lines, FormFactorSamples* out) const {
  constexpr uint64_t kTransferStream = 0x7f4a7c15f39cc060ULL;
  PCG32 rng(hash_values({receiver.key(), source.key(), kTransferStream}), seed_);
  const std::vector<Patch>& patches = scene_.patches();
  std::vector<int> rows(lines);
  std::iota(rows.begin(), rows.end(), 0);
  for (int k = lines - 1; k > 0; --k) std::swap(rows[k], rows[rng.next_u32() % uint32_t(k + 1)]);
  double sum = 0;
  for (int k = 0; k < lines; ++k) {
    float u = (float(k) + rng.uniform()) / float(lines);
    float v = (float(rows[k]) + rng.uniform()) / float(lines);
    SurfacePoint x = receiver.at({std::min(u, kOneMinusEpsilon), std::min(v, kOneMinusEpsilon)});
    float a = rng.uniform();
    SurfacePoint y = source.at({a, rng.uniform()});
    const Normal3& n_e = patches[y.element->patch].normal;
    float f = point_to_element(x, *y.element, n_e);
    if (f <= 0) continue;
    // A y behind x's tangent plane (its element straddles it) says nothing of visibility.
    if (dot(x.n, y.p - x.p) > 0) {
      ++out->rays;
      if (scene_.occluded(x.p, x.n, y.p, n_e)) continue;
    }
    sum += f / y.share;
  }
  // A form factor is at most 1; f / share, for the patch of a cluster chosen by area, can
  // exceed it by far when a small patch lies next to x.
  return std::min(1.0, sum / lines);
}

void FormFactorSampler::sample(const Element& receiver, const Element& source, int lines,
                               int points, FormFactorSamples* out) const {
  const std::vector<Patch>& patches = scene_.patches();
  sample(ElementPoints(receiver, patches[receiver.patch].normal),
         ElementPoints(source, patches[source.patch].normal), lines, points, out);
}

void FormFactorSampler::sample(const PointSource& receiver, const PointSource& source, int lines,
                               int points, FormFactorSamples* out) const {
  // The same pair always draws the same points, whichever thread asks and whenever.
  PCG32 rng(hash_values({receiver.key(), source.key()}), seed_);
  out->F.clear();
  out->point_factors.clear();
  out->unoccluded.clear();
  int receiver_points = points > 0 ? points : lines;
  int per_point = points > 0 ? lines : 1;
  out->lines_per_point = per_point;
  out->source_area = source.area();
  for (int m = 0; m < receiver_points; ++m) {
    float a = rng.uniform();
    SurfacePoint x = receiver.at({a, rng.uniform()});
    double sum = 0;
    for (int k = 0; k < per_point; ++k) {
      float b = rng.uniform();
      SurfacePoint y = source.at({b, rng.uniform()});
      float unoccluded = unoccluded_kernel(x, y, out);
      float f = 0;
      if (unoccluded > 0) {
        ++out->rays;
        if (!scene_.occluded(x.p, x.n, y.p, y.n)) f = unoccluded;
      }
      out->unoccluded.push_back(unoccluded);
      out->F.push_back(f);
      sum += f;
    }
    if (points > 0) out->point_factors.push_back(float(source.area() * sum / per_point));
  }
}

}  // namespace entropic
