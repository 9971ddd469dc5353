// Animation complexity (thesis §3.2): how much the visibility of a sequence of frames with the
// same cells changes, from each frame's joint distribution over cell pairs.
#pragma once

#include <span>
#include <vector>

#include "complexity/channel.h"

namespace entropic {

// sqrt(sum over (i, j) of (x_ij - y_ij)^2) between two sparse matrices (entries absent from one
// are 0 there; each (i, j) at most once in each).
double matrix_distance(std::span<const JointEntry> x, std::span<const JointEntry> y);

struct FramePair {
  double complexity = 0;  // C_a(k, k') of eq. 3.33: the distance between the I_ij matrices
  double euclidean = 0;   // D_e(k, k') of eqs. 3.35-3.36: the distance between the p_ij = a_i F_ij
};

FramePair compare_frames(std::span<const JointEntry> joint_k, std::span<const JointEntry> joint_l,
                         int cell_count);

}  // namespace entropic
