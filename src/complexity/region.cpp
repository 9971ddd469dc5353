#include "complexity/region.h"

#include <cmath>
#include <limits>

#include "complexity/channel.h"
#include "complexity/scene_complexity.h"

namespace entropic {

namespace {

// Eq. 3.45.
double cluster_index(double internal, double all) {
  double external = all - internal;
  return external != 0 ? internal / external : std::numeric_limits<double>::infinity();
}

}  // namespace

RegionComplexity region_complexity(const GlobalLineCounts& counts,
                                   const std::vector<bool>& in_region,
                                   const std::vector<double>& cell_area_share, double total_area) {
  RegionComplexity r;
  for (size_t c = 0; c < in_region.size(); ++c)
    if (in_region[c] && cell_area_share[c] > 0) {
      ++r.cells;
      r.area_share += cell_area_share[c];
    }
  for (const JointEntry& e : pair_information(segment_joint(counts), int(in_region.size()))) {
    if (!in_region[e.i]) continue;
    r.is += e.p;
    if (in_region[e.j]) r.is_internal += e.p;
  }
  // Each pair's oriented segments: n from i to j and n from j to i, each of value
  // log2(A_T F); IcS(s) takes the orientations leaving s, IcS(s, s) those inside it.
  const double log2_area = std::log2(total_area), oriented = 2.0 * double(counts.segments);
  for (const CellPair& p : counts.pairs) {
    double value = double(p.segments) * log2_area + p.sum_log2_kernel;
    int ends = int(in_region[p.i]) + int(in_region[p.j]);
    r.ic += ends * value / oriented;
    if (ends == 2) r.ic_internal += 2 * value / oriented;
  }
  r.cluster_index = cluster_index(r.is_internal, r.is);
  r.ic_cluster_index = cluster_index(r.ic_internal, r.ic);
  return r;
}

}  // namespace entropic
