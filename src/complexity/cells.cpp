#include "complexity/cells.h"

#include <fmt/format.h>

#include <stdexcept>

namespace entropic {

ElementTree uniform_cells(const std::vector<Patch>& patches, int levels) {
  if (levels < 0 || levels > kMaxSubdivisionLevels)
    throw std::invalid_argument(
        fmt::format("subdivision levels must be in 0..{}, got {}", kMaxSubdivisionLevels, levels));
  ElementTree tree(patches);
  for (int level = 0; level < levels; ++level) {
    size_t existing = tree.size();  // children are appended; only the old leaves split
    for (size_t e = 0; e < existing; ++e)
      if (tree[int(e)].is_leaf()) tree.subdivide(int(e));
  }
  return tree;
}

int cell_at(const ElementTree& cells, int patch, const Point3& p) {
  // Unsubdivided cells are the patches: no need to touch the (large, scattered) elements.
  if (cells.size() == size_t(cells.patch_count()) || cells[patch].is_leaf()) return patch;
  auto [a, b] = cells.patches()[patch].coordinates(p);
  return cells.leaf_at(patch, &a, &b);
}

}  // namespace entropic
