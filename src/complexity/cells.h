// The cells of the scene channel: the radiosity's patches (quads and triangles, curved shapes
// divided into a grid), or each patch split uniformly `levels` times into four by the
// radiosity's element quadtree (4^levels cells a patch).
#pragma once

#include <vector>

#include "radiosity/element.h"

namespace entropic {

inline constexpr int kMaxSubdivisionLevels = 8;

// A channel over some of the cells: per cell of the tree a_i = A_i / A_T (0 for cells outside
// it), and A_T.
struct CellShares {
  std::vector<double> a;
  double total_area = 0;
};

// Throws std::invalid_argument unless 0 <= levels <= kMaxSubdivisionLevels.
ElementTree uniform_cells(const std::vector<Patch>& patches, int levels);

// The cell (leaf) of `patch` that contains point p on it.
int cell_at(const ElementTree& cells, int patch, const Point3& p);

}  // namespace entropic
