// The JSON and JUnit files and the page of a hand-made suite result, field by field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "regress/junit.h"
#include "regress/report.h"
#include "regress/results_json.h"

namespace entropic {
namespace {

ImageMetrics metrics(double psnr_p, double rmse_p, double bias) {
  ImageMetrics m;
  m.mse[0] = 1;
  m.mse[1] = 2;
  m.mse[2] = 3;
  m.rmse_a = std::sqrt(2.0);
  m.rmse_p = rmse_p;
  m.psnr_a = 20;
  m.psnr_p = psnr_p;
  m.mse_linear = 0.25;
  m.mse_relative = 0.125;
  m.mean_bias = bias;
  return m;
}

SuiteResult sample_result() {
  SuiteResult r;
  r.suite = "test/regression/suite.toml";
  r.seconds = 12.5;
  CaseResult pass;
  pass.name = "box-path";
  pass.scene = "scenes/box.pbrt";
  pass.reference = "scenes/box.exr";
  pass.status = CaseStatus::Passed;
  pass.runs = {{0, metrics(30, 8, 0.01), 1.5, 16}, {1, metrics(32, 6, -0.01), 2.5, 16}};
  pass.metrics = metrics(31, 7, 0);
  pass.checks = {{"PSNRp", "psnr_p_min", true, 30, 31, true}};
  pass.seconds = 4.25;
  pass.width = 32;
  pass.height = 24;
  pass.spp = 16;
  CaseResult fail = pass;
  fail.name = "box-adaptive";
  fail.status = CaseStatus::Failed;
  fail.runs = {{std::nullopt, metrics(std::numeric_limits<double>::infinity(), 0, 0), 0.5, 12.5}};
  fail.metrics = fail.runs[0].metrics;
  fail.checks = {{"PSNRp", "psnr_p_min", true, 30, fail.metrics.psnr_p, true},
                 {"RMSEp", "rmse_p_max", false, 5, 6.5, false}};
  fail.adaptive = true;
  fail.spp = 12.5;
  CaseResult error;
  error.name = "broken";
  error.scene = "broken.pbrt";
  error.reference = "broken.exr";
  error.status = CaseStatus::Error;
  error.message = "broken.pbrt:3:1: error: unknown directive 'Shap' <&>";
  error.seconds = 0.125;
  r.cases = {pass, fail, error};
  return r;
}

TEST(ResultsJson, EveryField) {
  // As the file has it: dump() writes infinities as null.
  const nlohmann::json j = nlohmann::json::parse(results_json(sample_result()).dump());
  EXPECT_EQ(j["suite"], "test/regression/suite.toml");
  EXPECT_EQ(j["seconds"], 12.5);
  EXPECT_EQ(j["summary"], (nlohmann::json{{"cases", 3}, {"passed", 1}, {"failed", 1}, {"errors", 1}}));
  ASSERT_EQ(j["cases"].size(), 3u);
  const nlohmann::json& p = j["cases"][0];
  EXPECT_EQ(p["name"], "box-path");
  EXPECT_EQ(p["status"], "pass");
  EXPECT_EQ(p["scene"], "scenes/box.pbrt");
  EXPECT_EQ(p["reference"], "scenes/box.exr");
  EXPECT_EQ(p["message"], "");
  EXPECT_EQ(p["seconds"], 4.25);
  EXPECT_EQ(p["width"], 32);
  EXPECT_EQ(p["height"], 24);
  EXPECT_EQ(p["spp"], 16);
  EXPECT_EQ(p["adaptive"], false);
  EXPECT_EQ(p["metrics"]["psnr_p"], 31);
  EXPECT_EQ(p["metrics"]["rmse_p"], 7);
  EXPECT_EQ(p["metrics"]["psnr_a"], 20);
  EXPECT_EQ(p["metrics"]["mse_r"], 1);
  EXPECT_EQ(p["metrics"]["mse_g"], 2);
  EXPECT_EQ(p["metrics"]["mse_b"], 3);
  EXPECT_EQ(p["metrics"]["mse_linear"], 0.25);
  EXPECT_EQ(p["metrics"]["mse_relative"], 0.125);
  EXPECT_EQ(p["metrics"]["mean_bias"], 0);
  EXPECT_EQ(p["bounds"], (nlohmann::json::array({{{"metric", "PSNRp"}, {"key", "psnr_p_min"},
                                                  {"at_least", true}, {"limit", 30},
                                                  {"value", 31}, {"passed", true}}})));
  ASSERT_EQ(p["runs"].size(), 2u);
  EXPECT_EQ(p["runs"][0]["seed"], 0);
  EXPECT_EQ(p["runs"][0]["seconds"], 1.5);
  EXPECT_EQ(p["runs"][0]["spp"], 16);
  EXPECT_EQ(p["runs"][0]["metrics"]["psnr_p"], 30);
  EXPECT_EQ(p["runs"][1]["seed"], 1);
  EXPECT_EQ(p["runs"][1]["metrics"]["mean_bias"], -0.01);

  const nlohmann::json& f = j["cases"][1];
  EXPECT_EQ(f["status"], "fail");
  EXPECT_EQ(f["adaptive"], true);
  EXPECT_EQ(f["spp"], 12.5);
  EXPECT_TRUE(f["runs"][0]["seed"].is_null());           // the scene's own seed
  EXPECT_TRUE(f["metrics"]["psnr_p"].is_null());         // identical images: inf
  EXPECT_TRUE(f["bounds"][0]["value"].is_null());
  EXPECT_EQ(f["bounds"][1]["passed"], false);
  EXPECT_EQ(f["bounds"][1]["at_least"], false);
  EXPECT_EQ(f["bounds"][1]["value"], 6.5);

  const nlohmann::json& e = j["cases"][2];
  EXPECT_EQ(e["status"], "error");
  EXPECT_EQ(e["message"], "broken.pbrt:3:1: error: unknown directive 'Shap' <&>");
  EXPECT_TRUE(e["metrics"].is_null());
  EXPECT_TRUE(e["runs"].empty());
  EXPECT_TRUE(e["bounds"].empty());
}

TEST(Junit, EveryField) {
  EXPECT_EQ(junit_xml(sample_result()),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<testsuites name=\"entropic regress\" tests=\"3\" failures=\"1\" errors=\"1\" "
            "time=\"12.500\">\n"
            "  <testsuite name=\"suite.toml\" tests=\"3\" failures=\"1\" errors=\"1\" "
            "skipped=\"0\" time=\"12.500\">\n"
            "    <testcase name=\"box-path\" classname=\"regress\" time=\"4.250\">\n"
            "      <system-out>PSNRp 31.00 &gt;= 30.00</system-out>\n"
            "    </testcase>\n"
            "    <testcase name=\"box-adaptive\" classname=\"regress\" time=\"4.250\">\n"
            "      <failure message=\"RMSEp 6.50 &gt; 5.00\" type=\"bounds\">RMSEp 6.50 &gt; "
            "5.00</failure>\n"
            "      <system-out>PSNRp inf &gt;= 30.00\nRMSEp 6.50 &gt; 5.00</system-out>\n"
            "    </testcase>\n"
            "    <testcase name=\"broken\" classname=\"regress\" time=\"0.125\">\n"
            "      <error message=\"broken.pbrt:3:1: error: unknown directive &apos;Shap&apos; "
            "&lt;&amp;&gt;\" type=\"error\">broken.pbrt:3:1: error: unknown directive "
            "&apos;Shap&apos; &lt;&amp;&gt;</error>\n"
            "    </testcase>\n"
            "  </testsuite>\n"
            "</testsuites>\n");
}

TEST(ReportHtml, SummaryOnTopAndFailingCasesFirst) {
  const SuiteResult r = sample_result();
  std::vector<CaseImages> images(3);
  images[0] = {"box-path.reference.png", "box-path.render.png", "box-path.error.png", "", {0, 4}, {}};
  images[1] = {"a.reference.png", "a.render.png", "a.error.png", "a.spp.png", {0, 2}, {8, 32}};
  const std::string html = report_html(r, images);
  EXPECT_NE(html.find("<td id=\"summary-cases\">3</td>"), std::string::npos);
  EXPECT_NE(html.find("<td id=\"summary-passed\" class=\"pass\">1</td>"), std::string::npos);
  EXPECT_NE(html.find("<td id=\"summary-failed\" class=\"fail\">1</td>"), std::string::npos);
  EXPECT_NE(html.find("<td id=\"summary-errors\" class=\"error\">1</td>"), std::string::npos);
  const size_t summary = html.find("summary-cases");
  const size_t failed = html.find("<section class=\"case\" id=\"case-box-adaptive\">");
  const size_t broken = html.find("<section class=\"case\" id=\"case-broken\">");
  const size_t passed = html.find("<section class=\"case\" id=\"case-box-path\">");
  ASSERT_NE(failed, std::string::npos);
  ASSERT_NE(broken, std::string::npos);
  ASSERT_NE(passed, std::string::npos);
  EXPECT_LT(summary, failed);
  EXPECT_LT(failed, broken);  // suite order within the failing ones
  EXPECT_LT(broken, passed);
  EXPECT_NE(html.find("<img src=\"a.spp.png\""), std::string::npos);
  EXPECT_NE(html.find("samples per pixel, colour bar 8 .. 32"), std::string::npos);
  EXPECT_NE(html.find("8-bit RMSE per pixel, colour bar 0 .. 4"), std::string::npos);
  EXPECT_NE(html.find("unknown directive &apos;Shap&apos; &lt;&amp;&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);  // nothing to run, nothing to fetch
  EXPECT_EQ(html.find("http"), std::string::npos);
}

}  // namespace
}  // namespace entropic
