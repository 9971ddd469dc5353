// --compare on two fixed results files (test/regression/compare/), whose verdicts and noise
// are computed by hand in the comments.
#include "regress/compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace entropic {
namespace {

const std::string kDir = std::string(ENTROPIC_SOURCE_DIR) + "/test/regression/compare/";

TEST(Compare, FixedResultsFiles) {
  const Comparison c = compare_results(read_results_file(kDir + "a.json"),
                                       read_results_file(kDir + "b.json"));
  ASSERT_EQ(c.changes.size(), 5u);
  // steady: [30, 31, 32] -> [30.5, 31.5, 32.5]; both sample variances 1, so the noise is
  // sqrt(1/3 + 1/3) = 0.8165 and the +0.5 dB is within twice it.
  EXPECT_EQ(c.changes[0].name, "steady");
  EXPECT_DOUBLE_EQ(c.changes[0].psnr_a, 31);
  EXPECT_DOUBLE_EQ(c.changes[0].psnr_b, 31.5);
  ASSERT_TRUE(c.changes[0].noise);
  EXPECT_NEAR(*c.changes[0].noise, std::sqrt(2.0 / 3), 1e-12);
  EXPECT_EQ(c.changes[0].verdict, Verdict::WithinNoise);
  // improved: [30, 30.2, 29.8] -> [31, 31.2, 30.8]; variances 0.04, noise sqrt(0.08/3) = 0.1633,
  // +1 dB is 6.1 times it.
  EXPECT_EQ(c.changes[1].name, "improved");
  EXPECT_NEAR(*c.changes[1].noise, std::sqrt(0.08 / 3), 1e-12);
  EXPECT_EQ(c.changes[1].verdict, Verdict::Better);
  // regressed: one seed each, -0.5 dB.
  EXPECT_EQ(c.changes[2].verdict, Verdict::Worse);
  EXPECT_FALSE(c.changes[2].noise);
  EXPECT_EQ(c.changes[2].status_a, "pass");
  EXPECT_EQ(c.changes[2].status_b, "fail");
  // same: -0.004 dB is below the 0.01 dB the report shows.
  EXPECT_EQ(c.changes[3].verdict, Verdict::Unchanged);
  // identical: PSNRp null (identical images) in both.
  EXPECT_EQ(c.changes[4].name, "identical");
  EXPECT_TRUE(std::isinf(c.changes[4].psnr_a));
  EXPECT_EQ(c.changes[4].verdict, Verdict::Unchanged);
  EXPECT_EQ(c.only_a, std::vector<std::string>{"old-only"});
  EXPECT_EQ(c.only_b, std::vector<std::string>{"new-only"});

  EXPECT_EQ(format_comparison(c, "a.json", "b.json"),
            "compare: a.json (A) -> b.json (B), 5 cases compared\n"
            "worse (1):\n"
            "  regressed  PSNRp 35.00 -> 34.50 dB (-0.50 dB, one seed: no noise estimate)  "
            "pass -> fail\n"
            "better (1):\n"
            "  improved   PSNRp 30.00 -> 31.00 dB (+1.00 dB, 6.1x the noise 0.163 dB over 3 and "
            "3 seeds)  pass\n"
            "within noise (1):\n"
            "  steady     PSNRp 31.00 -> 31.50 dB (+0.50 dB, 0.6x the noise 0.816 dB over 3 and "
            "3 seeds)  pass\n"
            "unchanged (2):\n"
            "  same       PSNRp 28.00 -> 28.00 dB (-0.00 dB, one seed: no noise estimate)  pass\n"
            "  identical  PSNRp inf -> inf dB (+0.00 dB, one seed: no noise estimate)  pass\n"
            "only in a.json: old-only\n"
            "only in b.json: new-only\n"
            "not compared: broken (error in B: scene.pbrt:3:1: error: unknown directive 'Shap')\n");
}

TEST(Compare, NotAResultsFile) {
  try {
    compare_results(nlohmann::json::parse(R"({"cases": [{"name": "x"}]})"),
                    nlohmann::json::parse(R"({"cases": []})"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not a results file of entropic regress"),
              std::string::npos)
        << e.what();
  }
  try {
    read_results_file(kDir + "missing.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read '" + kDir + "missing.json': No such file or directory");
  }
}

}  // namespace
}  // namespace entropic
