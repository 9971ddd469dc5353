// The cells of the scene channel: the radiosity's patches (quads and triangles, curved shapes
// divided into a grid), or each patch split uniformly `levels` times into four by the
// radiosity's element quadtree (4^levels cells a patch).
#pragma once

#include "radiosity/element.h"

namespace entropic {

inline constexpr int kMaxSubdivisionLevels = 8;

// Throws std::invalid_argument unless 0 <= levels <= kMaxSubdivisionLevels.
ElementTree uniform_cells(const std::vector<Patch>& patches, int levels);

}  // namespace entropic
