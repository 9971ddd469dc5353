#include "media/majorant_grid.h"

#include <cmath>

namespace entropic {

MajorantGrid::MajorantGrid(int resolution,
                           const std::function<RGB(const Point3&, const Point3&)>& bound)
    : res_(resolution), cells_(size_t(resolution) * resolution * resolution) {
  float step = 1.0f / res_;
  for (int z = 0; z < res_; ++z)
    for (int y = 0; y < res_; ++y)
      for (int x = 0; x < res_; ++x)
        cells_[(size_t(z) * res_ + y) * res_ + x] =
            bound(Point3(x * step, y * step, z * step),
                  Point3((x + 1) * step, (y + 1) * step, (z + 1) * step));
}

void MajorantGrid::traverse(const Point3& o, const Vec3& d, float t0, float t1,
                            const std::function<bool(float, float, const RGB&)>& visit) const {
  Point3 start = o + d * t0;
  int c[3], step[3];
  float next_t[3], delta_t[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = std::clamp(int(start[a] * res_), 0, res_ - 1);
    if (d[a] == 0) {
      step[a] = 0;
      next_t[a] = delta_t[a] = kInfinity;
      continue;
    }
    step[a] = d[a] > 0 ? 1 : -1;
    float boundary = float(c[a] + (d[a] > 0 ? 1 : 0)) / res_;
    next_t[a] = t0 + (boundary - start[a]) / d[a];
    delta_t[a] = 1 / (std::abs(d[a]) * res_);
  }
  for (float t = t0; t < t1;) {
    int a = next_t[0] < next_t[1] ? (next_t[0] < next_t[2] ? 0 : 2) : (next_t[1] < next_t[2] ? 1 : 2);
    float t_end = std::min(t1, next_t[a]);
    if (!visit(t, t_end, cell(c[0], c[1], c[2]))) return;
    t = t_end;
    c[a] += step[a];
    if (c[a] < 0 || c[a] >= res_) return;
    next_t[a] += delta_t[a];
  }
}

}  // namespace entropic
