#include "radiosity/clusters.h"

#include <algorithm>
#include <numeric>

#include "radiosity/solver.h"

namespace entropic {

ClusterTree::ClusterTree(const ElementTree& tree) : tree_(tree) {
  const std::vector<Patch>& patches = tree.patches();
  std::vector<Point3> centres;
  for (const Patch& p : patches) centres.push_back(p.centre());
  patch_order_.resize(patches.size());
  std::iota(patch_order_.begin(), patch_order_.end(), 0);
  clusters_.emplace_back();
  build(0, 0, int(patches.size()), centres);
  cumulative_area_.assign(1, 0.0);
  for (int p : patch_order_) cumulative_area_.push_back(cumulative_area_.back() + patches[p].area);
}

void ClusterTree::build(int c, int first, int count, const std::vector<Point3>& centres) {
  const std::vector<Patch>& patches = tree_.patches();
  Cluster& cluster = clusters_[c];
  cluster.first_patch = first;
  cluster.patch_count = count;
  Bounds3 bounds;
  double rho_area = 0;
  for (int i = first; i < first + count; ++i) {
    const Patch& p = patches[patch_order_[i]];
    bounds.expand(centres[patch_order_[i]]);
    cluster.area += p.area;
    rho_area += scalar_of(p.reflectance) * p.area;
  }
  cluster.rho = cluster.area > 0 ? rho_area / cluster.area : 0;
  cluster.first_child = int(children_.size());
  if (count <= kClusterPatches) {
    for (int i = first; i < first + count; ++i)
      children_.push_back(NodeRef::element(patch_order_[i]));
    cluster.child_count = count;
    return;
  }
  // The median centroid along the longest axis; ties in a fixed order (patch indices).
  Vec3 extent = bounds.diagonal();
  int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  auto begin = patch_order_.begin() + first;
  int half = count / 2;
  std::nth_element(begin, begin + half, begin + count, [&](int a, int b) {
    float ca = centres[a][axis], cb = centres[b][axis];
    return ca != cb ? ca < cb : a < b;
  });
  int left = int(clusters_.size());
  cluster.child_count = 2;
  children_.push_back(NodeRef::cluster(left));
  children_.push_back(NodeRef::cluster(left + 1));
  clusters_.resize(clusters_.size() + 2);  // invalidates `cluster`
  clusters_[left].parent = clusters_[left + 1].parent = c;
  build(left, first, half, centres);
  build(left + 1, first + half, count - half, centres);
}

SurfacePoint ClusterTree::at(int c, Point2 u) const {
  const Cluster& cluster = clusters_[c];
  auto begin = cumulative_area_.begin() + cluster.first_patch;
  double lo = begin[0], hi = begin[cluster.patch_count];
  double x = lo + double(u.x) * (hi - lo);
  // The patch whose share of the cumulative area holds x.
  int k = int(std::upper_bound(begin + 1, begin + cluster.patch_count, x) - (begin + 1));
  int patch = patch_order_[cluster.first_patch + k];
  float s = float((x - begin[k]) / (begin[k + 1] - begin[k]));
  SurfacePoint point = ElementPoints(tree_[patch], tree_.patches()[patch].normal)
                           .at({std::clamp(s, 0.0f, kOneMinusEpsilon), u.y});
  point.share = float(tree_[patch].area / cluster.area);
  return point;
}

void ClusterTree::push(ElementTree& tree) {
  std::vector<RGB> irradiance(clusters_.size());
  for (size_t c = 0; c < clusters_.size(); ++c) {
    Cluster& cluster = clusters_[c];
    RGB E = cluster.parent >= 0 ? irradiance[cluster.parent] : RGB(0);
    if (cluster.area > 0) E += cluster.received / float(cluster.area);
    cluster.received = RGB(0);
    irradiance[c] = E;
    for (NodeRef child : children(int(c)))
      if (!child.is_cluster()) tree[child.index()].received += E * tree[child.index()].area;
  }
}

void ClusterTree::pull(const ElementTree& tree) {
  for (size_t c = clusters_.size(); c-- > 0;) {
    RGB power(0);
    for (NodeRef child : children(int(c)))
      power += child.is_cluster()
                   ? clusters_[child.index()].radiosity * float(clusters_[child.index()].area)
                   : tree[child.index()].radiosity * tree[child.index()].area;
    Cluster& cluster = clusters_[c];
    cluster.radiosity = cluster.area > 0 ? power / float(cluster.area) : RGB(0);
  }
}

}  // namespace entropic
