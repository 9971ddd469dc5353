#include "criteria/criterion.h"

#include <cmath>
#include <stdexcept>

namespace entropic {

NodeInfo node_info(const NodeSummary& summary, int level) {
  if (level < 1) throw std::invalid_argument("node_info: the level of a pixel is 1");
  // 4^(level - 1) exactly, without pow() at every evaluation.
  return {summary.mean_color() / std::ldexp(1.0f, 2 * (level - 1))};
}

float Criterion::evaluate(const NodeSummary& summary, const NodeInfo& node) const {
  if (!covers(summary.quantities(), quantities_))
    throw std::logic_error("Criterion::evaluate: the summary lacks quantities the criterion reads");
  if (summary.count() < 2) return 0;
  return value(summary, node);
}

CriterionRegistry& criterion_registry() {
  static CriterionRegistry registry("criterion");
  return registry;
}

}  // namespace entropic
