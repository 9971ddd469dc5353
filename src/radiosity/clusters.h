// The cluster hierarchy above the patches for Galerkin radiosity (clustering as Smits, Arvo
// and Greenberg 1994 and Sillion 1995 introduced it; RenderPark's GalerkinElement clusters):
// a binary tree of clusters, split at the median patch centroid along the longest axis,
// whose smallest clusters hold up to kClusterPatches patches (the roots of their quadtrees)
// as irregular children. Links can then join whole groups of patches, and hierarchical
// radiosity starts from one link of the root cluster to itself instead of k^2 patch pairs.
//
// A cluster stands for its patches (one-sided areas) with one radiosity and one irradiance
// (the isotropic approximation): as a source, every patch in it has the cluster's radiosity,
// the area-weighted mean of theirs; as a receiver, the power it gathers is spread over its
// patches as one irradiance, whatever their orientation.
#pragma once

#include <compare>
#include <cstdint>
#include <span>
#include <vector>

#include "core/rgb.h"
#include "radiosity/element.h"
#include "radiosity/form_factor.h"

namespace entropic {

inline constexpr int kClusterPatches = 4;

// A node that links join: a cluster or an element of the quadtrees (its ElementTree index).
class NodeRef {
 public:
  static NodeRef cluster(int c) { return NodeRef(uint32_t(c) | kClusterBit); }
  static NodeRef element(int e) { return NodeRef(uint32_t(e)); }
  bool is_cluster() const { return (bits_ & kClusterBit) != 0; }
  int index() const { return int(bits_ & ~kClusterBit); }
  auto operator<=>(const NodeRef&) const = default;

 private:
  static constexpr uint32_t kClusterBit = 1u << 31;
  explicit NodeRef(uint32_t bits) : bits_(bits) {}
  uint32_t bits_;
};

struct Cluster {
  double area = 0;  // of its patches
  double rho = 0;   // the area-weighted mean reflectance of its patches, as a scalar
  int parent = -1;
  int first_patch = 0, patch_count = 0;  // its patches: a range of ClusterTree::patch_order
  int first_child = 0, child_count = 0;  // its children: a range of ClusterTree::children
  RGB radiosity;  // B: the area-weighted mean of its children's
  RGB received;   // power gathered in the current iteration
};

class ClusterTree {
 public:
  // Clusters the roots of `tree` (one per patch); cluster 0 is the root.
  explicit ClusterTree(const ElementTree& tree);

  size_t size() const { return clusters_.size(); }
  const Cluster& operator[](int c) const { return clusters_[c]; }
  Cluster& operator[](int c) { return clusters_[c]; }
  std::span<const NodeRef> children(int c) const {
    return {children_.data() + clusters_[c].first_child, size_t(clusters_[c].child_count)};
  }
  // Distinct from every element key (those have the top bit clear).
  static uint64_t key(int c) { return (uint64_t(1) << 63) | uint64_t(c); }
  // The point of cluster c's patches for u uniform in [0,1)^2 (as PointSource::at), on the
  // root of the patch it falls on: u.x picks the patch by area and, rescaled, the place on it.
  SurfacePoint at(int c, Point2 u) const;

  // Spreads each cluster's received power, with its ancestors', over its patches as
  // irradiance and adds it to the patch roots' received power; clears the clusters'.
  void push(ElementTree& tree);
  // Each cluster's radiosity becomes the area-weighted mean of its children's (after the
  // element trees' push-pull).
  void pull(const ElementTree& tree);

 private:
  // Clusters patch_order_[first, first + count) as cluster `c`, then its children.
  void build(int c, int first, int count, const std::vector<Point3>& centres);

  const ElementTree& tree_;
  std::vector<Cluster> clusters_;  // parents before their children
  std::vector<NodeRef> children_;
  std::vector<int> patch_order_;
  std::vector<double> cumulative_area_;  // over patch_order_, starting at 0
};

}  // namespace entropic
