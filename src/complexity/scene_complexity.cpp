#include "complexity/scene_complexity.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace entropic {

std::vector<JointEntry> segment_joint(const GlobalLineCounts& counts) {
  std::vector<JointEntry> joint;
  joint.reserve(2 * counts.pairs.size());
  double oriented = 2.0 * double(counts.segments);
  for (const CellPair& p : counts.pairs) {
    double share = double(p.segments) / oriented;
    if (p.i == p.j) {
      joint.push_back({p.i, p.i, 2 * share});
    } else {
      joint.push_back({p.i, p.j, share});
      joint.push_back({p.j, p.i, share});
    }
  }
  return joint;
}

CellShares channel_shares(const ElementTree& cells, const GlobalLineCounts& counts) {
  // A patch side is in when some segment ends on it (any of its cells), so that cells too
  // small for the lines to reach still count.
  std::vector<bool> reached(size_t(cells.patch_count()), false);
  for (size_t c = 0; c < cells.size(); ++c)
    if (counts.segment_ends[c] > 0) reached[cells[int(c)].patch] = true;
  CellShares shares;
  shares.a.assign(cells.size(), 0.0);
  auto in = [&](size_t c) { return cells[int(c)].is_leaf() && reached[cells[int(c)].patch]; };
  for (size_t c = 0; c < cells.size(); ++c)
    if (in(c)) shares.total_area += cells[int(c)].area;
  for (size_t c = 0; c < cells.size(); ++c)
    if (in(c)) shares.a[c] = cells[int(c)].area / shares.total_area;
  return shares;
}

SceneComplexity scene_complexity(const ElementTree& cells, const GlobalLineCounts& counts) {
  if (counts.lines_hit == 0) throw std::runtime_error("the scene has no surface a line can meet");
  if (counts.segments == 0)
    throw std::runtime_error(
        "no line crosses two surfaces: the scene encloses nothing the measures could describe");
  SceneComplexity s;
  s.lines = counts.lines;
  s.lines_hit = counts.lines_hit;
  s.segments = counts.segments;
  s.grazing = counts.grazing;
  std::vector<JointEntry> joint = segment_joint(counts);
  s.channel = channel_measures(joint, int(cells.size()));

  CellShares shares = channel_shares(cells, counts);
  s.area = shares.total_area;
  uint64_t ends = 0, escapes = 0;
  for (size_t c = 0; c < cells.size(); ++c) {
    if (!(shares.a[c] > 0)) continue;
    ++s.cells;
    ends += counts.segment_ends[c];
    escapes += counts.escapes[c];
  }
  s.escaped_share = double(escapes) / double(escapes + ends);

  s.is_sampling_bias = (double(joint.size()) - 2.0 * s.cells + 1) /
                       (2.0 * double(counts.segments) * std::log(2.0));

  // Eq. 2.91: the unweighted mean of log2(A_T F(x <-> y)) over the segments.
  double sum_log2_kernel = 0;
  for (const CellPair& p : counts.pairs) sum_log2_kernel += p.sum_log2_kernel;
  s.ic_s = std::log2(s.area) + sum_log2_kernel / double(counts.segments);
  s.discretisation_error = s.ic_s - s.channel.IS;
  s.relative_accuracy = s.ic_s != 0 ? s.channel.IS / s.ic_s : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace entropic
