// Helpers for the shape tests: creating shapes through the registry, checks and statistics.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/param_dict.h"
#include "core/rng.h"
#include "core/test_params.h"
#include "shapes/shape.h"

namespace entropic::test {

constexpr double kPiD = std::numbers::pi;

inline void expect_vec_near(const Vec3& a, const Vec3& b, float eps = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

// The one Geometry a shape plugin creates; its directive stands at line 100.
inline std::shared_ptr<Geometry> make_shape(const std::string& name, std::vector<Parameter> params,
                                            const ShapeContext& ctx = {}) {
  ParamDict dict(std::move(params), test_loc(100));
  auto shapes = shape_registry().create(name, dict, ctx, test_loc(100));
  EXPECT_EQ(shapes.size(), 1u);
  return shapes.at(0);
}

// The hit record at a sampled point, as far as the pdf queries read it.
inline SurfaceInteraction hit_at(const ShapeSample& s) {
  SurfaceInteraction si;
  si.p = s.p;
  si.n = s.n;
  return si;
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
