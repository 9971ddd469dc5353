// Helpers shared by the criteria tests: samples and creation through the registry.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/test_params.h"
#include "criteria/criterion.h"

namespace entropic::testing {

inline std::shared_ptr<const Criterion> make_criterion(const std::string& name,
                                                       std::vector<Parameter> params = {}) {
  return criterion_registry().create(name, ParamDict(std::move(params), test_loc(1)),
                                     CriterionContext{}, test_loc(1));
}

// The message of the SceneError that creating the criterion throws ("" if none).
inline std::string creation_error(const std::string& name, std::vector<Parameter> params) {
  try {
    make_criterion(name, std::move(params));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// A hit at depth 1 with geometry factor 1 and colour `c`.
inline CriterionSample hit(RGB c, float geometry = 1, float depth = 1) {
  return CriterionSample{c, geometry, depth};
}
// Grey samples (equal channels) of the given values.
inline std::vector<CriterionSample> grey(const std::vector<float>& values) {
  std::vector<CriterionSample> s;
  for (float v : values) s.push_back(hit(RGB(v)));
  return s;
}

// The criterion's value for the samples, as a pixel (level 1) or a sub-pixel at `level`.
inline float evaluate(const Criterion& c, const std::vector<CriterionSample>& samples,
                      int level = 1) {
  NodeSummary summary = NodeSummary::of(samples, c.quantities());
  return c.evaluate(summary, node_info(summary, level));
}

}  // namespace entropic::testing
