#include "radiosity/links.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace entropic {

void sort_links(std::vector<Link>& links) {
  std::sort(links.begin(), links.end(), [](const Link& a, const Link& b) {
    return a.receiver != b.receiver ? a.receiver < b.receiver : a.source < b.source;
  });
}

void gather(const std::vector<Link>& links, Hierarchy& hierarchy) {
  std::vector<size_t> starts;  // where each receiver's links begin
  for (size_t i = 0; i < links.size(); ++i)
    if (i == 0 || links[i].receiver != links[i - 1].receiver) starts.push_back(i);
  starts.push_back(links.size());
  tbb::parallel_for(size_t(0), starts.size() - 1, [&](size_t r) {
    RGB sum(0);
    for (size_t i = starts[r]; i < starts[r + 1]; ++i)
      sum += hierarchy.radiosity(links[i].source) * links[i].F;
    NodeRef receiver = links[starts[r]].receiver;
    hierarchy.received(receiver) += sum * float(hierarchy.area(receiver));
  });
}

std::vector<float> contraction_gains(const std::vector<Link>& links, const Hierarchy& hierarchy) {
  const ElementTree& tree = hierarchy.tree();
  const ClusterTree& clusters = hierarchy.clusters();
  std::vector<double> element_sum(tree.size(), 0), cluster_sum(clusters.size(), 0);
  for (const Link& l : links)
    (l.receiver.is_cluster() ? cluster_sum : element_sum)[l.receiver.index()] += l.F;
  // Down the hierarchy: parents come before their children in both trees.
  for (int c = 0; c < int(clusters.size()); ++c) {
    if (clusters[c].parent >= 0) cluster_sum[c] += cluster_sum[clusters[c].parent];
    for (NodeRef child : clusters.children(c))
      if (!child.is_cluster()) element_sum[child.index()] += cluster_sum[c];
  }
  std::vector<float> gain(tree.size(), 1);
  for (int e = 0; e < int(tree.size()); ++e) {
    if (tree[e].parent >= 0) element_sum[e] += element_sum[tree[e].parent];
    double row = tree.patches()[tree[e].patch].reflectance.max_component() * element_sum[e];
    if (row > kMaxRow) gain[e] = float(kMaxRow / row);
  }
  return gain;
}

}  // namespace entropic
