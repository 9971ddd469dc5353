// Form factors between elements by area-to-area Monte Carlo (thesis eq. 2.31-2.32 = 5.10):
// point pairs x_k uniform on the receiver, y_k uniform on the source, and the point-to-point
// kernel F_k = cos(theta_x) cos(theta_y) / (pi r^2) V(x_k, y_k) (eq. 2.23) with Embree
// visibility. The same samples give F_ij = A_j mean(F_k), F_min, F_max and the distribution
// an oracle reads. Points come from a PointSource: an element, or (the Galerkin solver) a
// cluster of patches.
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

// A point on a patch, as a PointSource draws it.
struct SurfacePoint {
  Point3 p;
  Normal3 n;  // the patch's
  // The element it lies on (for a cluster, the root of the patch it fell on) and that
  // element's share of the source's area.
  const Element* element = nullptr;
  float share = 1;
  // The point stands for a cluster of patches seen as isotropic: its cosine in the kernel is
  // the mean projected-area factor 1/4 (the mean of max(0, cos) over all directions, so that
  // a cluster's projected area is a quarter of its one-sided area whichever way it is seen);
  // n only offsets the visibility ray.
  bool isotropic = false;
};

// Where form-factor points are drawn: uniformly over an area made of patches.
class PointSource {
 public:
  virtual ~PointSource() = default;
  // Names the area by where it is, not by when it was created: the key pair seeds the
  // points of a pair, so they do not depend on thread timing.
  virtual uint64_t key() const = 0;
  virtual float area() const = 0;
  virtual SurfacePoint sample(PCG32& rng) const = 0;
};

// The points of one element (two random numbers per point).
class ElementPoints final : public PointSource {
 public:
  ElementPoints(const Element& element, const Normal3& normal)
      : element_(element), normal_(normal) {}
  uint64_t key() const override { return element_.key(); }
  float area() const override { return element_.area; }
  SurfacePoint sample(PCG32& rng) const override;

 private:
  const Element& element_;
  Normal3 normal_;
};

class FormFactorSampler {
 public:
  // Adjacent elements make the kernel unbounded as r -> 0: r^2 is kept above
  // (min_distance)^2, min_distance = 1e-3 of the scene's diagonal, and such pairs are counted.
  FormFactorSampler(const PatchScene& scene, uint64_t seed);

  // `lines` pairs between receiver and source (points == 0), or `points` receiver points
  // with `lines` source points each (then F holds all points * lines values).
  void sample(const PointSource& receiver, const PointSource& source, int lines, int points,
              FormFactorSamples* out) const;
  // The same between two elements.
  void sample(const Element& receiver, const Element& source, int lines, int points,
              FormFactorSamples* out) const;
  // The kernel between two points on patches, visibility included.
  float kernel(const SurfacePoint& x, const SurfacePoint& y, FormFactorSamples* out) const;

  // F_ij to store in a link, by point-to-element factors: the mean over `lines` pairs of
  // F_{x_k -> e_k} V(x_k, y_k) / share_k, with e_k the element y_k lies on. Unlike
  // A_j mean(F_k), whose variance is infinite for elements that share an edge (F_k ~ 1/r^2
  // there), each term is bounded, and without occluders only the receiver points vary. Its
  // random stream differs from sample()'s for the same pair.
  double transfer(const PointSource& receiver, const PointSource& source, int lines,
                  FormFactorSamples* out) const;
  // The form factor from point x to the part of element e (of normal n_e) in front of x's
  // tangent plane, without occlusion: Lambert's contour integral (Cohen and Wallace, eq. 4.22);
  // 0 if e faces away from x.
  static float point_to_element(const SurfacePoint& x, const Element& e, const Normal3& n_e);

 private:
  const PatchScene& scene_;
  uint64_t seed_;
  float min_distance2_;
};

}  // namespace entropic
