#include "radiosity/gouraud.h"

#include <algorithm>
#include <unordered_map>

namespace entropic {

namespace {

using GridPoint = std::array<int32_t, 2>;

uint64_t vertex_key(const GridPoint& g) {
  return uint64_t(uint32_t(g[0])) << 32 | uint32_t(g[1]);
}

struct VertexValue {
  RGB sum = RGB(0);
  double weight = 0;
  RGB value() const { return weight > 0 ? sum / float(weight) : RGB(0); }
};

// Every vertex strictly inside the edge (a, b) lies at a dyadic point of it, and if one does,
// so does the midpoint (the neighbour's quadtree splits the edge in halves first): each one
// found takes the linear interpolation of the edge's ends.
void flatten_edge(const GridPoint& a, const GridPoint& b, std::unordered_map<uint64_t, RGB>& v) {
  if (std::abs(a[0] - b[0]) < 2 && std::abs(a[1] - b[1]) < 2) return;
  GridPoint m{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
  auto it = v.find(vertex_key(m));
  if (it == v.end()) return;
  it->second = (v.at(vertex_key(a)) + v.at(vertex_key(b))) * 0.5f;
  flatten_edge(a, m, v);
  flatten_edge(m, b, v);
}

}  // namespace

VertexRadiosity::VertexRadiosity(const ElementTree& tree) : tree_(tree), corners_(tree.size()) {
  std::vector<int> leaves;
  for (int root = 0; root < tree.patch_count(); ++root) {
    leaves.clear();
    std::vector<int> stack{root};
    while (!stack.empty()) {
      int e = stack.back();
      stack.pop_back();
      if (tree[e].is_leaf()) {
        leaves.push_back(e);
        continue;
      }
      for (int k = 0; k < 4; ++k) stack.push_back(tree[e].first_child + k);
    }
    std::unordered_map<uint64_t, VertexValue> sums;
    for (int e : leaves)
      for (int k = 0; k < tree[e].corner_count; ++k) {
        VertexValue& s = sums[vertex_key(tree[e].grid[k])];
        s.sum += tree[e].radiosity * tree[e].area;
        s.weight += tree[e].area;
      }
    std::unordered_map<uint64_t, RGB> values;
    for (const auto& [key, s] : sums) values[key] = s.value();
    // Coarse leaves first: the ends of an edge are final before its T-vertices are set.
    std::stable_sort(leaves.begin(), leaves.end(),
                     [&](int x, int y) { return tree[x].level < tree[y].level; });
    for (int e : leaves) {
      int n = tree[e].corner_count;
      for (int k = 0; k < n; ++k) flatten_edge(tree[e].grid[k], tree[e].grid[(k + 1) % n], values);
    }
    for (int e : leaves)
      for (int k = 0; k < tree[e].corner_count; ++k)
        corners_[e][k] = values.at(vertex_key(tree[e].grid[k]));
  }
}

RGB VertexRadiosity::at(int leaf, float a, float b) const {
  const std::array<RGB, 4>& c = corners_[leaf];
  if (tree_[leaf].corner_count == 3) return c[0] * (1 - a - b) + c[1] * a + c[2] * b;
  return (c[0] * (1 - a) + c[1] * a) * (1 - b) + (c[3] * (1 - a) + c[2] * a) * b;
}

}  // namespace entropic
