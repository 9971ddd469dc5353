// The whole hierarchy that Galerkin radiosity links: the clusters above the patches and the
// patches' element quadtrees below them, as one tree of NodeRefs, with what refinement and
// gathering read and write of a node.
#pragma once

#include <cstdint>
#include <vector>

#include "radiosity/clusters.h"
#include "radiosity/element.h"
#include "radiosity/form_factor.h"

namespace entropic {

class Hierarchy {
 public:
  Hierarchy(ElementTree& tree, ClusterTree& clusters, double min_area)
      : tree_(tree), clusters_(clusters), min_area_(min_area) {}

  NodeRef root() const { return NodeRef::cluster(0); }
  const ElementTree& tree() const { return tree_; }
  const ClusterTree& clusters() const { return clusters_; }

  double area(NodeRef n) const;
  double rho(NodeRef n) const;  // reflectance as a scalar (scalar_of)
  const RGB& radiosity(NodeRef n) const;
  RGB& received(NodeRef n);
  uint64_t key(NodeRef n) const;
  // Clusters always have children; elements while ElementTree::splittable allows.
  bool splittable(NodeRef n) const;
  // Whether taking n's children subdivides a leaf element (adds three leaves).
  bool adds_leaves(NodeRef n) const { return !n.is_cluster() && tree_[n.index()].is_leaf(); }
  // Appends n's children to `out`, subdividing a leaf element first (one thread at a time).
  void children(NodeRef n, std::vector<NodeRef>* out);

  // After gathering, the second half of a Jacobi step: every leaf's radiosity becomes its
  // emission plus its reflectance times the irradiance it and its ancestors (elements and
  // clusters) received, times gain[leaf] (one per element); elements and clusters above take
  // their children's area-weighted mean. Clears what was received.
  void push_pull(std::span<const float> gain = {});
  // Sum of B A over the patches, as a scalar.
  double total_power() const;

 private:
  ElementTree& tree_;
  ClusterTree& clusters_;
  double min_area_;
};

// The form-factor points of a node: over an element, or over a cluster's patches, which
// the point-pair kernel sees as facing every way (SurfacePoint::in_cluster).
class NodePoints final : public PointSource {
 public:
  NodePoints(const Hierarchy& hierarchy, NodeRef node) : hierarchy_(hierarchy), node_(node) {}
  uint64_t key() const override { return hierarchy_.key(node_); }
  float area() const override { return float(hierarchy_.area(node_)); }
  SurfacePoint at(Point2 u) const override;

 private:
  const Hierarchy& hierarchy_;
  NodeRef node_;
};

}  // namespace entropic
