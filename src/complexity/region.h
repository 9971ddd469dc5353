// Region complexity (thesis §3.3): how much of the scene's information a region s (a set of
// cells: an object) takes part in, how much stays inside it, and the cluster index between the
// two. Both the discrete channel's (eqs. 3.43-3.44) and the continuous (eqs. 3.37-3.40) forms.
#pragma once

#include <vector>

#include "complexity/global_lines.h"

namespace entropic {

struct RegionComplexity {
  int cells = 0;
  double area_share = 0;  // of A_T
  // Discrete: IS(s) = sum_{i in s} I_i (eq. 3.43), IS(s, s) = sum_{i, j in s} I_ij (eq. 3.44).
  double is = 0, is_internal = 0;
  // Continuous, from oriented segments (each segment counted from both ends, over 2 |G|, so that
  // the regions of a partition add up to IcS): IcS(s) and IcS(s, s) (eqs. 3.37-3.40).
  double ic = 0, ic_internal = 0;
  // Cluster index (eq. 3.45): internal over external dependence, I(s, s) / (I(s) - I(s, s));
  // infinite for a region that depends on nothing outside it.
  double cluster_index = 0, ic_cluster_index = 0;
};

// `in_region` and `cell_area_share` (the channel's a_i, channel_shares()) per cell of the tree;
// `total_area` is the channel's A_T (eq. 2.91's).
RegionComplexity region_complexity(const GlobalLineCounts& counts,
                                   const std::vector<bool>& in_region,
                                   const std::vector<double>& cell_area_share, double total_area);

}  // namespace entropic
