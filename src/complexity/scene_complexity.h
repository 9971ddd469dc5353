// The scene complexity measures of thesis §2.6 from global lines: the discrete channel over
// the scene's cells (eqs. 2.85-2.89), the continuous mutual information Ic_S (eq. 2.91) and
// the discretisation error between them (eq. 2.92).
#pragma once

#include <cstdint>

#include "complexity/cells.h"
#include "complexity/channel.h"
#include "complexity/global_lines.h"

namespace entropic {

struct SceneComplexity {
  ChannelMeasures channel;
  double ic_s = 0;                  // eq. 2.91, bits
  double discretisation_error = 0;  // delta = Ic_S - IS (eq. 2.92)
  double relative_accuracy = 0;     // IS / Ic_S (NaN when Ic_S = 0)
  // The upward bias of IS estimated from finitely many segments, by Miller and Madow's
  // first-order term (K - R - C + 1) / (2 N ln 2) for K joint cells seen, R = C cells and N
  // segments (each segment's two orientations are one sample): when it is not small against
  // IS, the cells are too many for the lines.
  double is_sampling_bias = 0;
  // The cells of the patch sides segments reach: the scene's inner surfaces. The sides of
  // surfaces that only face outwards (the outside of a closed room) get no segment and are
  // not part of it.
  int cells = 0;
  double area = 0;  // A_T, of those cells
  uint64_t lines = 0, lines_hit = 0, segments = 0, grazing = 0;
  // Of the line ends on those cells, the share that leave the scene: 0 for a closed scene,
  // where every direction from an inner surface meets another one.
  double escaped_share = 0;
};

// The joint distribution of the segments' ends over the cells, p_ij = n_ij / (2 n): each
// segment counts in both orientations, so p is symmetric (reciprocity a_i F_ij = a_j F_ji
// holds exactly) and its row sums, the cells' shares of segment ends, estimate a_i = A_i / A_T.
std::vector<JointEntry> segment_joint(const GlobalLineCounts& counts);

// The cells of the channel (those of the patch sides segments reach) with a_i = A_i / A_T.
CellShares channel_shares(const ElementTree& cells, const GlobalLineCounts& counts);

// Throws std::runtime_error if no line has a segment (no geometry, or nothing that encloses
// anything).
SceneComplexity scene_complexity(const ElementTree& cells, const GlobalLineCounts& counts);

}  // namespace entropic
