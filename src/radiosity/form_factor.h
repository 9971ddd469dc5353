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
  // The same lines' kernels without visibility.
  std::vector<float> unoccluded;
  uint64_t rays = 0;      // visibility rays traced
  uint64_t singular = 0;  // pairs closer than the distance bound (see below)
  int lines_per_point = 1;  // with point_factors
  double source_area = 0;

  // If all N lines were blocked but some face each other, replaces F (and point_factors) by
  // the unoccluded kernels times (0 + 1) / (N + 2), Laplace's rule of succession for the
  // visible fraction after N blocked lines: a few lines cannot tell a pair seen through a
  // gap from a hidden one. Returns whether it did.
  bool assume_partly_visible();
};

// A point on a patch, as a PointSource draws it.
struct SurfacePoint {
  Point3 p;
  Normal3 n;  // the patch's
  // The element it lies on (for a cluster, the root of the patch it fell on) and that
  // element's share of the source's area.
  const Element* element = nullptr;
  float share = 1;
  // The point stands for a cluster of patches: the kernel takes |cos| at it, as if its patch
  // faced the other point (see galerkin.cpp).
  bool in_cluster = false;
};

// Where form-factor points are drawn: uniformly over an area made of patches.
class PointSource {
 public:
  virtual ~PointSource() = default;
  // Names the area by where it is, not by when it was created: the key pair seeds the
  // points of a pair, so they do not depend on thread timing.
  virtual uint64_t key() const = 0;
  virtual float area() const = 0;
  // The point for u uniform in [0,1)^2: uniformly distributed over the area, and strata of
  // u give strata of the area.
  virtual SurfacePoint at(Point2 u) const = 0;
};

// The points of one element (two random numbers per point).
class ElementPoints final : public PointSource {
 public:
  ElementPoints(const Element& element, const Normal3& normal)
      : element_(element), normal_(normal) {}
  uint64_t key() const override { return element_.key(); }
  float area() const override { return element_.area; }
  SurfacePoint at(Point2 u) const override;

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
  // The kernel between two points on patches without visibility (0 if they face away).
  float unoccluded_kernel(const SurfacePoint& x, const SurfacePoint& y,
                          FormFactorSamples* out) const;

  // F_ij to store in a link, by point-to-element factors: the mean over `lines` pairs of
  // F_{x_k -> e_k} V(x_k, y_k) / share_k (at most 1), with e_k the element y_k lies on and the
  // receiver points x_k stratified (Latin hypercube). Unlike A_j mean(F_k), whose variance is
  // infinite for elements that share an edge (F_k ~ 1/r^2 there), each term is bounded, and
  // without occluders only the smooth F_{x -> e} varies, over strata. Its random stream
  // differs from sample()'s for the same pair.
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
