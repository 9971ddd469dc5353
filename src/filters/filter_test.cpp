#include "filters/filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "core/test_params.h"
#include "filters/filter_sampler.h"

namespace entropic {
namespace {

std::shared_ptr<const Filter> make(const std::string& name, std::vector<Parameter> params = {}) {
  return filter_registry().create(name, ParamDict(std::move(params), test_loc(1)), FilterContext{},
                                  test_loc(1));
}

// 2D integral of `f` over the filter's support by the midpoint rule on n x n cells.
template <typename F>
double integrate(const Filter& filter, F&& f, int n = 1024) {
  Vec2 r = filter.radius();
  double sum = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      sum +=
          f(Point2(float(-r.x + 2 * r.x * (x + 0.5) / n), float(-r.y + 2 * r.y * (y + 0.5) / n)));
  return sum * 4 * r.x * r.y / (double(n) * n);
}

TEST(Filters, DefaultRadiiAreThoseOfPbrtV4) {
  EXPECT_EQ(make("box")->radius(), Vec2(0.5f, 0.5f));
  EXPECT_EQ(make("gaussian")->radius(), Vec2(1.5f, 1.5f));
  EXPECT_EQ(make("triangle")->radius(), Vec2(2, 2));
  EXPECT_EQ(make("mitchell")->radius(), Vec2(2, 2));
  EXPECT_EQ(make("sinc")->radius(), Vec2(4, 4));
  EXPECT_EQ(make("lanczos")->radius(), Vec2(4, 4));
  EXPECT_EQ(make("box", {float_param("xradius", 1.5f)})->radius(), Vec2(1.5f, 0.5f));
}

TEST(Filters, HandComputedValues) {
  auto box = make("box");
  EXPECT_EQ(box->evaluate({0.4f, -0.5f}), 1.0f);
  EXPECT_EQ(box->evaluate({0.6f, 0}), 0.0f);
  auto triangle = make("triangle");
  EXPECT_FLOAT_EQ(triangle->evaluate({0.5f, -1}), 1.5f * 1);
  EXPECT_EQ(triangle->evaluate({2.5f, 0}), 0.0f);
  // Gaussian, sigma 1/2: g(x) = e^(-2 x^2) sqrt(2 / pi), minus g(1.5) = e^-4.5 sqrt(2 / pi).
  auto gaussian = make("gaussian");
  const double g0 = std::sqrt(2 / M_PI), g15 = std::exp(-4.5) * g0, g1 = std::exp(-2.0) * g0;
  EXPECT_NEAR(gaussian->evaluate({0, 0}), (g0 - g15) * (g0 - g15), 1e-6);
  EXPECT_NEAR(gaussian->evaluate({1, 0}), (g1 - g15) * (g0 - g15), 1e-6);
  EXPECT_EQ(gaussian->evaluate({1.6f, 0}), 0.0f);
  // Mitchell B = C = 1/3 on [-2, 2]: M(0) = 8/9, M(1) = 1/18, M(1.5) = -5/144 (a negative
  // lobe), M(2) = 0; the radius 2 makes 2x/r = x.
  auto mitchell = make("mitchell");
  EXPECT_NEAR(mitchell->evaluate({0, 0}), 64.0 / 81, 1e-6);
  EXPECT_NEAR(mitchell->evaluate({1, 0}), 1.0 / 18 * 8 / 9, 1e-6);
  EXPECT_NEAR(mitchell->evaluate({0, -1.5f}), -5.0 / 144 * 8 / 9, 1e-6);
  EXPECT_NEAR(mitchell->evaluate({2, 0}), 0, 1e-6);
  // Radius 4 stretches the cubic: x = 2 maps to 1.
  auto wide = make("mitchell", {float_param("xradius", 4), float_param("yradius", 4)});
  EXPECT_NEAR(wide->evaluate({2, 0}), 1.0 / 18 * 8 / 9, 1e-6);
  // Lanczos, tau 3: sinc(1/2) sinc(1/6) = (2 / pi) (3 / pi); zero at the integers.
  auto sinc = make("sinc");
  EXPECT_NEAR(sinc->evaluate({0.5f, 0}), 6 / (M_PI * M_PI), 1e-6);
  EXPECT_NEAR(sinc->evaluate({0, 2}), 0, 1e-6);
  EXPECT_EQ(sinc->evaluate({4.5f, 0}), 0.0f);
}

TEST(Filters, IntegralsMatchAnalyticAndNumericalValues) {
  EXPECT_FLOAT_EQ(make("box")->integral(), 1);
  EXPECT_FLOAT_EQ(make("box", {float_param("xradius", 1), float_param("yradius", 2)})->integral(),
                  8);
  EXPECT_FLOAT_EQ(make("triangle")->integral(), 16);
  EXPECT_FLOAT_EQ(make("mitchell")->integral(), 1);
  for (const char* name : {"box", "triangle", "gaussian", "mitchell", "sinc"}) {
    auto f = make(name, {float_param("xradius", 1.25f)});
    double numeric = integrate(*f, [&](Point2 p) { return f->evaluate(p); });
    EXPECT_NEAR(f->integral(), numeric, 2e-4 * std::abs(numeric)) << name;
  }
}

// Pearson's chi-square of `samples` binned on a bins x bins grid over the support against
// the expected counts `expected(bin)`; bins expecting fewer than 5 samples are pooled.
template <typename Expected>
double chi_square(const std::vector<Point2>& samples, Vec2 r, int bins, Expected&& expected,
                  int* dof) {
  std::vector<double> observed(size_t(bins) * bins, 0);
  for (Point2 p : samples) {
    int x = std::clamp(int((p.x + r.x) / (2 * r.x) * bins), 0, bins - 1);
    int y = std::clamp(int((p.y + r.y) / (2 * r.y) * bins), 0, bins - 1);
    observed[size_t(y) * bins + x] += 1;
  }
  double chi2 = 0, pooled_obs = 0, pooled_exp = 0;
  *dof = -1;
  for (int i = 0; i < bins * bins; ++i) {
    double e = expected(i % bins, i / bins);
    if (e < 5) {
      pooled_obs += observed[i];
      pooled_exp += e;
      continue;
    }
    chi2 += sqr(observed[i] - e) / e;
    ++*dof;
  }
  if (pooled_exp > 0) {
    chi2 += sqr(pooled_obs - pooled_exp) / pooled_exp;
    ++*dof;
  }
  return chi2;
}

// The 1e-4 upper quantile of chi-square with k degrees of freedom (Wilson-Hilferty).
double chi_square_threshold(int k) {
  const double z = 3.719;  // standard normal 1e-4 upper quantile
  return k * std::pow(1 - 2.0 / (9 * k) + z * std::sqrt(2.0 / (9 * k)), 3);
}

// Sampled positions follow the density the filter is sampled from: |f| / integral for the
// exactly sampled filters, the tabulated density for the others.
TEST(FilterSampling, PositionsFollowTheirDensity) {
  constexpr int kSamples = 200000, kBins = 8;
  for (const char* name : {"box", "triangle", "gaussian", "mitchell", "sinc"}) {
    auto f = make(name, {float_param("yradius", 1.75f)});
    Vec2 r = f->radius();
    PCG32 rng(17, 3);
    std::vector<Point2> samples;
    for (int i = 0; i < kSamples; ++i) {
      float ux = rng.uniform(), uy = rng.uniform();
      FilterSample s = f->sample({ux, uy});
      ASSERT_LE(std::abs(s.p.x), r.x);
      ASSERT_LE(std::abs(s.p.y), r.y);
      samples.push_back(s.p);
    }
    bool exact = std::string(name) == "box" || std::string(name) == "triangle";
    FilterSampler table(*f);
    auto density = [&](Point2 p) { return exact ? f->evaluate(p) / f->integral() : table.pdf(p); };
    auto expected = [&](int bx, int by) {
      // Integrate the density over the bin on a grid fine enough to resolve table cells.
      constexpr int n = 64;
      double sum = 0, w = 2 * r.x / kBins, h = 2 * r.y / kBins;
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
          sum += density(Point2(float(-r.x + w * (bx + (x + 0.5) / n)),
                                float(-r.y + h * (by + (y + 0.5) / n))));
      return sum * w * h / (n * n) * kSamples;
    };
    int dof;
    double chi2 = chi_square(samples, r, kBins, expected, &dof);
    EXPECT_LT(chi2, chi_square_threshold(dof)) << name << " dof " << dof;
  }
}

// A tabulated filter's weight is f(p) over the tabulated |f| of p's cell, i.e.
// f(p) / (pdf(p) * table_integral()), not merely its sign.
TEST(FilterSampling, TabulatedWeightIsFilterOverTableValue) {
  for (const char* name : {"gaussian", "mitchell", "sinc"}) {
    auto f = make(name);
    FilterSampler table(*f);
    PCG32 rng(3, 9);
    int mismatches = 0;
    for (int i = 0; i < 10000; ++i) {
      float ux = rng.uniform(), uy = rng.uniform();
      FilterSample s = f->sample({ux, uy});
      double expected = f->evaluate(s.p) / (table.pdf(s.p) * table.table_integral());
      // pdf(p) recomputes the cell from p, which may round into the neighbour on an edge.
      if (std::abs(s.weight - expected) > 1e-4 * std::abs(expected) + 1e-7) ++mismatches;
    }
    EXPECT_LT(mismatches, 10) << name;
  }
}

// E[weight g(p)] = integral of f g / (integral of |f| as sampled): exactly sampled filters
// weigh 1 and divide by the true integral; tabulated ones divide by the table's integral.
// Checked with jittered stratified u (one sample per cell of a 512 x 512 grid): unbiased,
// and with a standard error far below the tolerance.
TEST(FilterSampling, WeightedSamplesEstimateTheFilteredIntegral) {
  auto g = [](Point2 p) { return 1 + 0.5 * p.x + 0.25 * p.x * p.y + 0.2 * p.y * p.y; };
  for (const char* name : {"box", "triangle", "gaussian", "mitchell", "sinc"}) {
    auto f = make(name, {float_param("xradius", 1.25f)});
    bool exact = std::string(name) == "box" || std::string(name) == "triangle";
    double normaliser = exact ? f->integral() : FilterSampler(*f).table_integral();
    constexpr int n = 512;
    double sum = 0, sum_weight = 0;
    float min_weight = kInfinity, max_weight = -kInfinity;
    PCG32 rng(5, 11);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        float jx = rng.uniform(), jy = rng.uniform();
        FilterSample s = f->sample({(x + jx) / n, (y + jy) / n});
        sum += s.weight * g(s.p);
        sum_weight += s.weight;
        min_weight = std::min(min_weight, s.weight);
        max_weight = std::max(max_weight, s.weight);
      }
    double expected = integrate(*f, [&](Point2 p) { return f->evaluate(p) * g(p); }) / normaliser;
    EXPECT_NEAR(sum / (n * n), expected, 2e-3 * std::abs(expected)) << name;
    EXPECT_NEAR(sum_weight / (n * n), f->integral() / normaliser, 2e-3) << name;
    if (exact) {
      EXPECT_EQ(min_weight, 1.0f) << name;
      EXPECT_EQ(max_weight, 1.0f) << name;
    } else if (std::string(name) == "gaussian") {
      EXPECT_GT(min_weight, 0.0f);
    } else {
      EXPECT_LT(min_weight, -0.5f) << name;  // negative lobes: weights near -1
      EXPECT_GT(max_weight, 0.5f) << name;
    }
  }
}

TEST(FilterErrors, NonPositiveParametersAreReported) {
  auto error = [](const std::string& name, std::vector<Parameter> params) -> std::string {
    try {
      make(name, std::move(params));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error("box", {float_param("xradius", -1, 7)}),
            "s.pbrt:7:5: error: xradius must be positive, got -1");
  EXPECT_EQ(error("mitchell", {float_param("yradius", 0, 2)}),
            "s.pbrt:2:5: error: yradius must be positive, got 0");
  EXPECT_EQ(error("gaussian", {float_param("sigma", -0.5f, 4)}),
            "s.pbrt:4:5: error: sigma must be positive, got -0.5");
  EXPECT_EQ(error("sinc", {float_param("tau", 0, 5)}),
            "s.pbrt:5:5: error: tau must be positive, got 0");
  EXPECT_EQ(error("triangle", {float_param("radius", 2, 3)}),
            "s.pbrt:3:5: error: unknown parameter 'radius' for filter 'triangle'; valid "
            "parameters: \"float xradius\", \"float yradius\"");
}

}  // namespace
}  // namespace entropic
