// Helpers for the shape tests: parameter lists as the parser would build them, and
// creating shapes through the registry.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/param_dict.h"
#include "core/rng.h"
#include "shapes/shape.h"

namespace entropic::test {

inline FileLoc loc_at(int line) {
  static auto file = source_file("shapes.pbrt");
  return FileLoc{file, line, 7};
}

inline Parameter number_param(ParamType type, const std::string& name, std::vector<double> values,
                              int line = 1) {
  Parameter p{type, name, std::move(values), {}, {}, loc_at(line)};
  return p;
}

inline Parameter string_param(const std::string& name, const std::string& value, int line = 1) {
  Parameter p{ParamType::String, name, {}, {value}, {}, loc_at(line)};
  return p;
}

inline std::shared_ptr<Geometry> make_shape(const std::string& name, std::vector<Parameter> params,
                                            const ShapeContext& ctx = {}) {
  ParamDict dict(std::move(params), loc_at(100));
  auto shapes = shape_registry().create(name, dict, ctx, loc_at(100));
  EXPECT_EQ(shapes.size(), 1u);
  return shapes.at(0);
}

inline ShapeContext context(const Transform& t, bool reverse = false) {
  ShapeContext ctx;
  ctx.object_to_world = t;
  ctx.reverse_orientation = reverse;
  return ctx;
}

// The message of the SceneError that `f` throws, or "" if it throws none.
template <typename F>
std::string scene_error(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// Pearson's chi-square statistic of observed counts against expected probabilities.
inline double chi_square(const std::vector<int>& counts, const std::vector<double>& probs, int n) {
  double x2 = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    double expected = probs[i] * n;
    x2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  return x2;
}

inline Point2 uniform2(PCG32& rng) { return Point2(rng.uniform(), rng.uniform()); }

}  // namespace entropic::test
