#include "radiosity/hierarchy.h"

#include "radiosity/solver.h"

namespace entropic {

double Hierarchy::area(NodeRef n) const {
  return n.is_cluster() ? clusters_[n.index()].area : double(tree_[n.index()].area);
}

double Hierarchy::rho(NodeRef n) const {
  if (n.is_cluster()) return clusters_[n.index()].rho;
  return scalar_of(tree_.patches()[tree_[n.index()].patch].reflectance);
}

const RGB& Hierarchy::radiosity(NodeRef n) const {
  return n.is_cluster() ? clusters_[n.index()].radiosity : tree_[n.index()].radiosity;
}

RGB& Hierarchy::received(NodeRef n) {
  return n.is_cluster() ? clusters_[n.index()].received : tree_[n.index()].received;
}

uint64_t Hierarchy::key(NodeRef n) const {
  return n.is_cluster() ? ClusterTree::key(n.index()) : tree_[n.index()].key();
}

bool Hierarchy::splittable(NodeRef n) const {
  return n.is_cluster() || tree_.splittable(n.index(), min_area_);
}

void Hierarchy::children(NodeRef n, std::vector<NodeRef>* out) {
  if (n.is_cluster()) {
    std::span<const NodeRef> c = clusters_.children(n.index());
    out->insert(out->end(), c.begin(), c.end());
    return;
  }
  int e = n.index();
  if (tree_[e].is_leaf()) tree_.subdivide(e);
  for (int k = 0; k < 4; ++k) out->push_back(NodeRef::element(tree_[e].first_child + k));
}

void Hierarchy::push_pull(std::span<const float> gain) {
  // ElementTree::push_pull adds the reflected radiosity to the leaves' radiosity: from the
  // emission, that is B = E + rho (gathered irradiance), the Jacobi update.
  const std::vector<Patch>& patches = tree_.patches();
  for (int e = 0; e < int(tree_.size()); ++e)
    if (tree_[e].is_leaf()) tree_[e].radiosity = patches[tree_[e].patch].emission;
  clusters_.push(tree_);
  tree_.push_pull(gain);
  clusters_.pull(tree_);
}

double Hierarchy::total_power() const {
  double sum = 0;
  for (int p = 0; p < tree_.patch_count(); ++p)
    sum += scalar_of(tree_[p].radiosity) * tree_[p].area;
  return sum;
}

SurfacePoint NodePoints::at(Point2 u) const {
  if (node_.is_cluster()) {
    SurfacePoint point = hierarchy_.clusters().at(node_.index(), u);
    point.in_cluster = true;
    return point;
  }
  const ElementTree& tree = hierarchy_.tree();
  const Element& e = tree[node_.index()];
  return ElementPoints(e, tree.patches()[e.patch].normal).at(u);
}

}  // namespace entropic
