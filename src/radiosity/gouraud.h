// Radiosity at the leaves' corners for Gouraud shading. A vertex takes the area-weighted mean
// of the leaves around it in its patch; a T-vertex (a corner of small leaves in the middle of
// a larger leaf's edge) takes instead the value the larger leaf interpolates there, so that
// the shading has no cracks.
#pragma once

#include <array>
#include <vector>

#include "core/rgb.h"
#include "radiosity/element.h"

namespace entropic {

class VertexRadiosity {
 public:
  explicit VertexRadiosity(const ElementTree& tree);

  const std::array<RGB, 4>& corners(int leaf) const { return corners_[leaf]; }
  // Leaf `leaf`'s radiosity at its element coordinates (a, b): bilinear in quads,
  // barycentric in triangles.
  RGB at(int leaf, float a, float b) const;

 private:
  const ElementTree& tree_;
  std::vector<std::array<RGB, 4>> corners_;  // per element; only leaves are filled
};

}  // namespace entropic
