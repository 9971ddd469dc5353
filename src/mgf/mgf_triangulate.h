// Triangulation of MGF faces: concave polygons, seams and faces with holes, by ear clipping
// (Eberly, "Triangulation by Ear Clipping", 2002; holes joined to the outer contour by
// mutually visible bridges). Debian ships no C++ ear-clipping library (mapbox earcut only as
// a Python module), hence our own.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/math.h"

namespace entropic {

using IndexTriangle = std::array<int, 3>;

// Triangles of the polygon `loop` (indices into `points`), wound like the polygon: n - 2 of
// them covering it exactly when it is simple (collinear vertices included). Empty if the
// polygon has no area.
std::vector<IndexTriangle> triangulate_polygon(std::span<const Point3> points,
                                               std::span<const int> loop);

// The same for an outer contour with holes inside it (either winding): each hole is bridged
// to a visible vertex first, so n vertices in h holes give n + 2h - 2 triangles.
std::vector<IndexTriangle> triangulate_with_holes(std::span<const Point3> points,
                                                  std::span<const int> outer,
                                                  std::span<const std::vector<int>> holes);

// Newell's normal of a polygon (area-weighted, not normalised).
Vec3 polygon_normal(std::span<const Point3> points, std::span<const int> loop);

}  // namespace entropic
