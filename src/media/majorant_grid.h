// A coarse grid of extinction bounds over a medium's box (pbrt-v4's MajorantGrid, 16^3 by
// default): each cell holds the largest sigma_t inside it, and a 3D DDA (Amanatides and Woo
// 1987) cuts a ray into one majorant segment per cell crossed, so that tracking through
// sparse smoke takes long steps where the grid is thin.
#pragma once

#include <functional>
#include <vector>

#include "core/math.h"
#include "core/rgb.h"

namespace entropic {

class MajorantGrid {
 public:
  // `bound(lo, hi)` gives the largest sigma_t over the cell [lo, hi] of the unit cube.
  MajorantGrid(int resolution, const std::function<RGB(const Point3&, const Point3&)>& bound);

  int resolution() const { return res_; }
  const RGB& cell(int x, int y, int z) const { return cells_[(size_t(z) * res_ + y) * res_ + x]; }

  // Visits the cells crossed by o + t d (unit-cube coordinates) for t in [t0, t1], which must
  // lie inside the cube, in order, with their t ranges; stops when visit returns false.
  void traverse(const Point3& o, const Vec3& d, float t0, float t1,
                const std::function<bool(float, float, const RGB&)>& visit) const;

 private:
  int res_;
  std::vector<RGB> cells_;
};

}  // namespace entropic
