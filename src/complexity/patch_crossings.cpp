#include "complexity/patch_crossings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace entropic {

PatchCrossings::PatchCrossings(const std::vector<Patch>& patches) {
  std::vector<PolygonCrossings::Polygon> polygons;
  for (int i = 0; i < int(patches.size()); ++i) {
    const Patch& p = patches[i];
    if (p.twin >= 0 && p.twin < i) continue;  // a back twin: its front stands for the polygon
    if (p.twin >= 0 && p.twin != i + 1)
      throw std::invalid_argument("a patch's back twin must follow it");
    polygons.push_back({p.corners, p.corner_count});
    front_.push_back(p.twin >= 0 ? i : ~i);
  }
  bool two_sided = true;
  for (size_t k = 0; k < front_.size() && two_sided; ++k) two_sided = front_[k] == int(2 * k);
  if (two_sided) front_.clear();
  polygons_ = std::make_unique<PolygonCrossings>(polygons);
}

void PatchCrossings::crossings(const PacketRay& ray, std::vector<Crossing>* crossings) const {
  thread_local std::vector<PolygonHit> found;  // kept between calls: one allocation a thread
  found.clear();
  polygons_->intersect_every(ray, &found);
  crossings->clear();
  for (const PolygonHit& h : found) {
    auto [front, back] = sides(h.polygon);
    // The patches' corners wind counter-clockwise around their normals, as Embree's do.
    float cosine = dot(ray.d, h.normal) / length(h.normal);
    Crossing c{h.t, ray.o + ray.d * h.t, front, back, std::abs(cosine)};
    if (cosine > 0) std::swap(c.arrival, c.leaving);
    if (c.arrival >= 0) crossings->push_back(c);  // not the back of a one-sided polygon
  }
  std::sort(crossings->begin(), crossings->end(), [](const Crossing& a, const Crossing& b) {
    return a.t != b.t ? a.t < b.t : a.arrival < b.arrival;
  });
}

}  // namespace entropic
