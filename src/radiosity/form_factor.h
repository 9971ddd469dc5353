// Form factors between elements by area-to-area Monte Carlo (thesis eq. 2.31-2.32 = 5.10):
// point pairs x_k uniform on the receiver, y_k uniform on the source, and the point-to-point
// kernel F_k = cos(theta_x) cos(theta_y) / (pi r^2) V(x_k, y_k) (eq. 2.23) with Embree
// visibility. The same samples give F_ij = A_j mean(F_k), F_min, F_max and the distribution
// an oracle reads.
#pragma once

#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "radiosity/element.h"
#include "radiosity/patches.h"

namespace entropic {

struct FormFactorSamples {
  std::vector<float> F;  // F_k, one per line
  // Point-to-element factors F_{x_m -> j} at `points` receiver points, each the mean of its
  // own lines times A_j (for the received-radiosity oracle, eq. 2.69); empty otherwise.
  std::vector<float> point_factors;
  uint64_t rays = 0;      // visibility rays traced
  uint64_t singular = 0;  // pairs closer than the distance bound (see below)
};

class FormFactorSampler {
 public:
  // Adjacent elements make the kernel unbounded as r -> 0: r^2 is kept above
  // (min_distance)^2, min_distance = 1e-3 of the scene's diagonal, and such pairs are counted.
  FormFactorSampler(const PatchScene& scene, uint64_t seed);

  // `lines` pairs between receiver and source (points == 0), or `points` receiver points
  // with `lines` source points each (then F holds all points * lines values).
  void sample(const Element& receiver, const Element& source, int lines, int points,
              FormFactorSamples* out) const;
  // The kernel between two points on patches, visibility included.
  float kernel(const Point3& x, const Normal3& nx, const Point3& y, const Normal3& ny,
               FormFactorSamples* out) const;

 private:
  const PatchScene& scene_;
  uint64_t seed_;
  float min_distance2_;
};

}  // namespace entropic
