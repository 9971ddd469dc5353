// The radiosity solution as files and pictures: the leaf elements as a binary PLY mesh with
// per-vertex radiosity, and the mesh picture (leaf edges drawn over the shaded view, as the
// thesis' figures 5.4-5.16 show its meshes).
#pragma once

#include <functional>
#include <string>

#include "cameras/camera.h"
#include "core/math.h"
#include "image/image.h"
#include "radiosity/element.h"
#include "radiosity/gouraud.h"

namespace entropic {

// Every leaf as a polygon of its own corners, with the corners' Gouraud radiosity both as
// float properties (radiosity_r, _g, _b: W/m^2) and as 8-bit sRGB colours of the radiance
// B / pi. Written under a temporary name and renamed. Throws std::runtime_error on failure.
void write_mesh_ply(const std::string& path, const ElementTree& tree,
                    const VertexRadiosity& vertices);

// What a camera ray shows: its colour and the leaf element it reached (-1: none).
struct ShadedHit {
  RGB color;
  int leaf = -1;
};

// The view through the pixel centres of `bounds` with a one-pixel dark line wherever the leaf
// element changes from one pixel to the next.
Image mesh_picture(const Camera& camera, const Bounds2i& bounds, float exposure,
                   const std::function<ShadedHit(const Ray&)>& shade);

}  // namespace entropic
