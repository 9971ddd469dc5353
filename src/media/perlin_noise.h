// Gradient noise in 3D (Perlin 2002, "Improving noise": quintic fade, gradients towards the
// twelve cube edges), for the procedural cloud medium. The permutation is entropic's own
// (a fixed PCG32 shuffle), so clouds look like pbrt-v4's in kind, not voxel for voxel.
#pragma once

#include "core/math.h"

namespace entropic {

float perlin_noise(const Point3& p);      // in about [-1, 1], zero at integer lattice points
Vec3 perlin_noise_gradient(const Point3& p);  // by central differences

}  // namespace entropic
