// Parameters of the "adaptive" sampler: checks, forwarding to the criterion, exact errors.
#include <gtest/gtest.h>

#include "core/test_params.h"
#include "samplers/adaptive_sampling.h"
#include "samplers/sampler.h"

namespace entropic {
namespace {

FileLoc at(int line) { return test_file_loc("s.pbrt", line, 9); }

Parameter int_param(const std::string& n, int v, int line) {
  return make_number_param(ParamType::Integer, n, {double(v)}, at(line));
}
Parameter float_param(const std::string& n, float v, int line) {
  return make_number_param(ParamType::Float, n, {double(v)}, at(line));
}
Parameter string_param(const std::string& n, const std::string& v, int line) {
  return make_string_param(ParamType::String, n, {v}, at(line));
}

std::shared_ptr<Sampler> make(std::vector<Parameter> params) {
  return sampler_registry().create("adaptive", ParamDict(std::move(params), at(1)),
                                   SamplerContext{{32, 32}}, at(1));
}

std::string error_of(std::vector<Parameter> params) {
  try {
    make(std::move(params));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(AdaptiveSampler, ExposesItsSettingsAndForwardsCriterionParameters) {
  auto s = make({string_param("criterion", "kl", 2), float_param("epsilon", 0.25f, 3),
                 int_param("batchsamples", 4, 4), string_param("preset", "thesis", 5)});
  const AdaptiveSampling* a = s->adaptive();
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->preset, AdaptivePreset::Thesis);
  EXPECT_EQ(a->scheme, AdaptiveScheme::Batch);
  EXPECT_EQ(a->initial_samples, 8);
  EXPECT_FLOAT_EQ(a->epsilon, 0.25f);  // the criterion's epsilon is the default threshold
  EXPECT_EQ(a->batch_samples, 4);
  EXPECT_EQ(a->max_spp, 512);
  EXPECT_EQ(s->samples_per_pixel(), 512);
  auto tree = make({string_param("scheme", "tree", 2), int_param("maxdepth", 3, 3)});
  EXPECT_EQ(tree->adaptive()->max_spp, 8 * 16);
  auto budget = make({string_param("scheme", "tree", 2), float_param("targetspp", 60, 3)});
  EXPECT_FLOAT_EQ(budget->adaptive()->target_spp, 60);
  EXPECT_EQ(sampler_registry().create("sobol", ParamDict(), SamplerContext{{4, 4}}, at(1))
                ->adaptive(),
            nullptr);
}

// The display preset (the default): cs-sqrt, its own threshold, and first samples and
// batches from the target (the power of two nearest targetspp / 4 in [8, 64], and half of it).
TEST(AdaptiveSampler, DisplayPresetTakesItsSamplesFromTheTarget) {
  auto plain = make({});
  const AdaptiveSampling* a = plain->adaptive();
  EXPECT_EQ(a->preset, AdaptivePreset::Display);
  EXPECT_EQ(a->criterion->count_power(), 1);  // cs-sqrt: (1/n) mean(Y) sqrt(D)
  EXPECT_FLOAT_EQ(a->epsilon, 5e-4f);
  EXPECT_EQ(a->initial_samples, 16);
  EXPECT_EQ(a->batch_samples, 8);
  auto expect_samples = [](float target, int initial, int batch) {
    auto s = make({float_param("targetspp", target, 2)});
    EXPECT_EQ(s->adaptive()->initial_samples, initial) << target;
    EXPECT_EQ(s->adaptive()->batch_samples, batch) << target;
  };
  expect_samples(60, 16, 8);     // 15 -> 16
  expect_samples(240, 64, 32);   // 60 -> 64
  expect_samples(500, 64, 32);   // 125 -> 128, capped at 64
  expect_samples(20, 8, 4);      // 5 -> 4, raised to 8
  expect_samples(6, 6, 3);       // 8 is more than the target
  // Given counts win.
  auto given = make({float_param("targetspp", 60, 2), int_param("initialsamples", 8, 3)});
  EXPECT_EQ(given->adaptive()->initial_samples, 8);
  EXPECT_EQ(given->adaptive()->batch_samples, 8);
  // The other schemes and the thesis preset keep the criterion's own threshold.
  auto tree = make({string_param("scheme", "tree", 2)});
  EXPECT_FLOAT_EQ(tree->adaptive()->epsilon, 0.005f);
  auto cycles = make({string_param("preset", "cycles", 2), float_param("targetspp", 60, 3)});
  EXPECT_FLOAT_EQ(cycles->adaptive()->epsilon, 0.01f);  // the cycles criterion's threshold
  EXPECT_EQ(cycles->adaptive()->criterion->quantities(), kHalfMean);
  EXPECT_EQ(cycles->adaptive()->initial_samples, 16);
  std::string e = error_of({string_param("preset", "fast", 2)});
  EXPECT_NE(e.find("display, thesis, cycles"), std::string::npos) << e;
}

TEST(AdaptiveSampler, UnknownCriterionListsTheValidOnes) {
  std::string e = error_of({string_param("criterion", "hl-sqrtt", 2)});
  EXPECT_EQ(e.rfind("s.pbrt:2:9: error: unknown criterion 'hl-sqrtt'", 0), 0u) << e;
  EXPECT_NE(e.find("hl-sqrt"), std::string::npos);
  EXPECT_NE(e.find("kl"), std::string::npos);
}

TEST(AdaptiveSampler, UnknownParameterIsReportedByTheCriterion) {
  std::string e = error_of({string_param("criterion", "kl", 2), float_param("deltaa", 1, 5)});
  EXPECT_EQ(e.rfind("s.pbrt:5:9: error: unknown parameter 'deltaa' for criterion 'kl'", 0), 0u)
      << e;
}

TEST(AdaptiveSampler, RejectsContradictoryOrInvalidSettings) {
  EXPECT_EQ(error_of({float_param("threshold", 0.1f, 2), float_param("targetspp", 60, 3)}),
            "s.pbrt:3:9: error: targetspp and threshold are mutually exclusive: a target sets "
            "the threshold (first given at s.pbrt:2:9)");
  EXPECT_EQ(error_of({string_param("scheme", "tree", 2), int_param("nodesamples", 6, 3)}),
            "s.pbrt:3:9: error: nodesamples must be a multiple of 4 (N_r = 4 quadrants), got 6");
  EXPECT_EQ(error_of({float_param("targetspp", 4, 2), int_param("initialsamples", 8, 3)}),
            "s.pbrt:2:9: error: targetspp must lie between the 8 samples every pixel gets and "
            "maxspp 512, got 4");
  EXPECT_EQ(error_of({string_param("scheme", "tree", 2), int_param("maxspp", 64, 3)}),
            "s.pbrt:3:9: error: parameter 'maxspp' is not used by sampler 'adaptive' with these "
            "settings");
  EXPECT_EQ(error_of({string_param("scheme", "tree", 2), int_param("nodesamples", 4, 3),
                      int_param("maxdepth", 2, 4), float_param("targetspp", 20, 5)}),
            "s.pbrt:5:9: error: targetspp must lie between the 4 samples every pixel gets and "
            "maxspp 16, got 20");
  std::string e = error_of({string_param("scheme", "quad", 2)});
  EXPECT_NE(e.find("batch, tree, supersample"), std::string::npos) << e;
}

}  // namespace
}  // namespace entropic
