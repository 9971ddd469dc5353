// Pixel refinement criteria (thesis chapters 2, 4 and 6): given the samples of a node (a
// pixel or a sub-pixel of the quadtree), a criterion returns a value, and the node is refined
// (more samples in the batch scheme, a split in the tree scheme, a larger share of the
// budget in the supersampling scheme) iff value >= epsilon (footnote 12: a failed test means
// refine). Criteria are pure functions of (summary, node, parameters), so one criterion
// object serves every scheme and thread.
//
// How the schemes use them:
//   - batch (chapter 6): summarise the pixel's samples, NodeInfo at level 1, refine() after
//     each batch until it says stop or maxspp is reached.
//   - tree (section 4.4): one summary per node (reusing the parent's samples in the quadrant),
//     node_info(summary, level) for q_n of eq. 4.21, split while refine() and level < 4.
//   - supersample (section 4.3): evaluate() of every pixel after the first pass is the
//     contrast map; the remaining budget goes to pixels in proportion to it.
#pragma once

#include <memory>

#include "core/registry.h"
#include "core/rgb.h"
#include "criteria/node_summary.h"

namespace entropic {

// What a criterion knows about the node beyond its samples.
struct NodeInfo {
  // Node importance q_n per channel (eqs. 4.20, 4.21), unnormalised: the channel mean for a
  // pixel (level 1), mean / 4^(n-1) for a level-n sub-pixel of the quadtree.
  RGB importance;
};

// q_n ~ mean_n / N_r^(n-1) with N_r = 4 regions per split (eq. 4.21, Prop. 3).
// `level` is 1 for a pixel, > 1 for a sub-pixel (a std::invalid_argument if < 1).
NodeInfo node_info(const NodeSummary& summary, int level);

class Criterion {
 public:
  // `count_power`: the value falls as n^-count_power with the sample count n at a fixed spread
  // of the samples (1 for the (1/n)-weighted divergences, 1/2 for ct's standard error, 0 for
  // the contrasts), so that the display preset can take the spread out of it
  // (integrators/display_priority.h).
  Criterion(float epsilon, Quantities quantities, float count_power = 0)
      : epsilon_(epsilon), quantities_(quantities), count_power_(count_power) {}
  virtual ~Criterion() = default;

  // The statistics summaries must accumulate for this criterion.
  Quantities quantities() const { return quantities_; }
  // The threshold of the criterion's "epsilon" parameter.
  float epsilon() const { return epsilon_; }
  float count_power() const { return count_power_; }

  // The refinement value of a node. A node with fewer than two kept samples cannot show any
  // contrast (log 1 = 0, no sample variance): its value is 0, i.e. stop. The schemes always
  // start with at least two samples; this only triggers when invalid samples were dropped.
  // A std::logic_error if the summary lacks quantities().
  float evaluate(const NodeSummary& summary, const NodeInfo& node) const;
  bool refine(const NodeSummary& summary, const NodeInfo& node) const {
    return refine(summary, node, epsilon_);
  }
  // With another threshold (e.g. for tuning epsilon to a sample budget).
  bool refine(const NodeSummary& summary, const NodeInfo& node, float epsilon) const {
    return evaluate(summary, node) >= epsilon;
  }

 private:
  // evaluate() for a summary of at least two samples with the declared quantities.
  virtual float value(const NodeSummary& summary, const NodeInfo& node) const = 0;

  float epsilon_;
  Quantities quantities_;
  float count_power_;
};

struct CriterionContext {};

using CriterionRegistry = Registry<std::shared_ptr<const Criterion>, CriterionContext>;
CriterionRegistry& criterion_registry();

}  // namespace entropic
