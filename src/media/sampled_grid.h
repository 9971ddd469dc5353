// Values on an nx x ny x nz lattice over the unit cube (pbrt-v4's SampledGrid): sample
// (x, y, z) sits at the centre of its voxel, ((x + 0.5) / nx, ...); lookups interpolate
// trilinearly and treat samples beyond the lattice as zero, so a grid fades out over its
// outermost half voxel. T is float (densities) or RGB (rgbgrid's coefficients).
#pragma once

#include <cmath>
#include <vector>

#include "core/math.h"
#include "core/rgb.h"

namespace entropic {

inline float component_max(float a, float b) { return std::max(a, b); }
inline RGB component_max(const RGB& a, const RGB& b) {
  return {std::max(a.r, b.r), std::max(a.g, b.g), std::max(a.b, b.b)};
}

template <typename T>
class SampledGrid {
 public:
  // `values` in x-fastest order; their count must be nx * ny * nz.
  SampledGrid(std::vector<T> values, int nx, int ny, int nz)
      : values_(std::move(values)), n_{nx, ny, nz} {}

  T lookup(const Point3& p) const {
    float x = p.x * n_[0] - 0.5f, y = p.y * n_[1] - 0.5f, z = p.z * n_[2] - 0.5f;
    int ix = int(std::floor(x)), iy = int(std::floor(y)), iz = int(std::floor(z));
    float dx = x - ix, dy = y - iy, dz = z - iz;
    auto lerp = [](float t, const T& a, const T& b) { return a * (1 - t) + b * t; };
    auto plane = [&](int k) {
      return lerp(dy, lerp(dx, at(ix, iy, k), at(ix + 1, iy, k)),
                  lerp(dx, at(ix, iy + 1, k), at(ix + 1, iy + 1, k)));
    };
    return lerp(dz, plane(iz), plane(iz + 1));
  }

  // The component-wise largest lookup() over the box [lo, hi] of the unit cube: the largest
  // sample among those that interpolation inside the box reaches.
  T max_over(const Point3& lo, const Point3& hi) const {
    int first[3], last[3];
    for (int a = 0; a < 3; ++a) {
      first[a] = std::max(0, int(std::floor(lo[a] * n_[a] - 0.5f)));
      last[a] = std::min(n_[a] - 1, int(std::floor(hi[a] * n_[a] - 0.5f)) + 1);
    }
    T m = T(0);
    for (int z = first[2]; z <= last[2]; ++z)
      for (int y = first[1]; y <= last[1]; ++y)
        for (int x = first[0]; x <= last[0]; ++x) m = component_max(m, at(x, y, z));
    return m;
  }

 private:
  T at(int x, int y, int z) const {
    if (x < 0 || y < 0 || z < 0 || x >= n_[0] || y >= n_[1] || z >= n_[2]) return T(0);
    return values_[(size_t(z) * n_[1] + y) * n_[0] + x];
  }

  std::vector<T> values_;
  int n_[3];
};

}  // namespace entropic
