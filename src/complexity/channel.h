// The scene information channel (thesis §2.6.1): a Markov chain over the cells of a scene
// whose transition probabilities are the form factors F_ij and whose stationary distribution
// is a_i, with joint p_ij = a_i F_ij = a_j F_ji. Logarithms are base 2 (bits), 0 log 0 = 0.
#pragma once

#include <span>
#include <vector>

namespace entropic {

// One entry p_ij of the joint distribution (both orientations appear: p_ij and p_ji).
struct JointEntry {
  int i = 0, j = 0;
  double p = 0;
};

struct ChannelMeasures {
  double HP = 0;  // positional entropy, eq. 2.85: -sum a_i log a_i
  double HS = 0;  // scene entropy, eqs. 2.86-2.87: sum_i a_i (-sum_j F_ij log F_ij)
  double HJ = 0;  // joint entropy, eq. 2.88: -sum a_i F_ij log(a_i F_ij)
  double IS = 0;  // mutual information, eq. 2.89: sum a_i F_ij log(F_ij / a_j)
};

// The measures of a joint distribution over cells 0 .. cell_count-1 (entries summing to 1;
// a_i is the row sum, F_ij = p_ij / a_i).
ChannelMeasures channel_measures(std::span<const JointEntry> joint, int cell_count);

// The joint's entries with p replaced by the pair's share of IS,
// I_ij = a_i F_ij log(F_ij / a_j) (eqs. 2.93 and 3.32; symmetric, negative where F_ij < a_j).
std::vector<JointEntry> pair_information(std::span<const JointEntry> joint, int cell_count);

}  // namespace entropic
