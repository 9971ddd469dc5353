// Command-line overrides: what ends up in the description, and the errors for bad flags.
#include "builder/overrides.h"

#include <gtest/gtest.h>

#include "integrators/integrator.h"
#include "parser/scene_builder.h"
#include "samplers/sampler.h"

namespace entropic {
namespace {

SceneDescription scene_with(const std::string& sampler_line) {
  return read_scene_string("Film \"rgb\" \"integer xresolution\" [ 8 ] \"integer yresolution\" [ 8 ]\n" +
                               sampler_line + "\nWorldBegin\n",
                           "s.pbrt");
}

const Parameter& param(const SceneEntity& e, const std::string& name) {
  const Parameter* p = e.params.find(name);
  if (!p) throw std::runtime_error("no parameter " + name);
  return *p;
}

void expect_number(const SceneEntity& e, const std::string& name, ParamType type, double v) {
  const Parameter& p = param(e, name);
  EXPECT_EQ(p.type, type) << name;
  ASSERT_EQ(p.numbers.size(), 1u) << name;
  EXPECT_EQ(p.numbers[0], v) << name;
}

void expect_string(const SceneEntity& e, const std::string& name, const std::string& v) {
  const Parameter& p = param(e, name);
  EXPECT_EQ(p.type, ParamType::String) << name;
  ASSERT_EQ(p.strings.size(), 1u) << name;
  EXPECT_EQ(p.strings[0], v) << name;
}

std::string error_of(SceneDescription d, const SceneOverrides& o) {
  try {
    apply_overrides(d, o);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

// The sampler plugin accepts what the overrides produced (types, names, values).
void expect_builds(const SceneDescription& d) {
  EXPECT_NO_THROW(sampler_registry().create(d.sampler.name, d.sampler.params,
                                            SamplerContext{Point2i{8, 8}}, d.sampler.loc));
}

TEST(Overrides, SppSplitsIntoTheMostSquareStrata) {
  SceneDescription d = scene_with("Sampler \"stratified\"");
  SceneOverrides o;
  o.spp = 60;
  apply_overrides(d, o);
  expect_number(d.sampler, "xsamples", ParamType::Integer, 10);
  expect_number(d.sampler, "ysamples", ParamType::Integer, 6);
  EXPECT_EQ(requested_spp(d), 60);
}

TEST(Overrides, NewSamplerKeepsSeedAndSampleCountAndDropsTheRest) {
  SceneDescription d = scene_with(
      "Sampler \"stratified\" \"integer xsamples\" 8 \"integer ysamples\" 4 \"bool jitter\" false "
      "\"integer seed\" 7");
  SceneOverrides o;
  o.sampler = "halton";
  apply_overrides(d, o);
  EXPECT_EQ(d.sampler.name, "halton");
  expect_number(d.sampler, "pixelsamples", ParamType::Integer, 32);
  expect_number(d.sampler, "seed", ParamType::Integer, 7);
  EXPECT_FALSE(d.sampler.params.has("xsamples"));
  EXPECT_FALSE(d.sampler.params.has("jitter"));
  expect_builds(d);
}

TEST(Overrides, ParametersBothSamplersDeclareSurvive) {
  SceneDescription d =
      scene_with("Sampler \"halton\" \"integer pixelsamples\" 16 \"string randomization\" \"owen\"");
  SceneOverrides o;
  o.sampler = "sobol";
  apply_overrides(d, o);
  expect_string(d.sampler, "randomization", "owen");
  expect_number(d.sampler, "pixelsamples", ParamType::Integer, 16);
  expect_builds(d);
}

TEST(Overrides, AdaptiveSamplerWrapsTheOldOneAndTargetsItsCount) {
  SceneDescription d = scene_with(
      "Sampler \"stratified\" \"integer xsamples\" 8 \"integer ysamples\" 8 \"integer seed\" 3");
  SceneOverrides o;
  o.sampler = "adaptive";
  apply_overrides(d, o);
  expect_number(d.sampler, "targetspp", ParamType::Float, 64);
  // A permuted stratified grid is not stratified in its prefixes, so the adaptive sampler
  // keeps its own base (sobol) instead.
  EXPECT_FALSE(d.sampler.params.has("base"));
  expect_number(d.sampler, "seed", ParamType::Integer, 3);
  EXPECT_FALSE(d.sampler.params.has("xsamples"));
  EXPECT_EQ(requested_spp(d), 64);
  expect_builds(d);

  SceneDescription halton = scene_with("Sampler \"halton\" \"integer pixelsamples\" 16");
  apply_overrides(halton, o);
  expect_string(halton.sampler, "base", "halton");
  expect_builds(halton);
}

TEST(Overrides, InfiniteThresholdIsAccepted) {
  SceneDescription d = scene_with("Sampler \"adaptive\"");
  SceneOverrides o;
  o.threshold = kInfinity;
  apply_overrides(d, o);
  expect_number(d.sampler, "threshold", ParamType::Float, kInfinity);
  expect_builds(d);
  SceneOverrides zero;
  zero.threshold = 0.0f;
  EXPECT_EQ(error_of(d, zero),
            "<command line>: error: --threshold must be positive (inf: never refine)");
  // --param takes inf for a float too.
  SceneDescription p = scene_with("Sampler \"adaptive\"");
  SceneOverrides param;
  param.params = {{"float threshold", {"inf"}}};
  apply_overrides(p, param);
  expect_number(p.sampler, "threshold", ParamType::Float, kInfinity);
}

TEST(Overrides, FromAdaptiveTheTargetBecomesTheCount) {
  SceneDescription d = scene_with("Sampler \"adaptive\" \"float targetspp\" 60 \"string criterion\" \"kl\"");
  SceneOverrides o;
  o.sampler = "stratified";
  apply_overrides(d, o);
  expect_number(d.sampler, "xsamples", ParamType::Integer, 10);
  expect_number(d.sampler, "ysamples", ParamType::Integer, 6);
  EXPECT_FALSE(d.sampler.params.has("criterion"));
  expect_builds(d);
}

TEST(Overrides, AdaptiveFlagsSetTheSamplersParameters) {
  SceneDescription d = scene_with("Sampler \"adaptive\" \"float threshold\" 0.5");
  SceneOverrides o;
  o.criterion = "kl-sqrt";
  o.scheme = "batch";
  o.targetspp = 60;
  apply_overrides(d, o);
  expect_string(d.sampler, "criterion", "kl-sqrt");
  expect_string(d.sampler, "scheme", "batch");
  expect_number(d.sampler, "targetspp", ParamType::Float, 60);
  EXPECT_FALSE(d.sampler.params.has("threshold"));
  expect_builds(d);
}

TEST(Overrides, ThresholdReplacesTheTarget) {
  SceneDescription d = scene_with("Sampler \"adaptive\" \"float targetspp\" 60");
  SceneOverrides o;
  o.threshold = 0.25f;
  apply_overrides(d, o);
  expect_number(d.sampler, "threshold", ParamType::Float, 0.25);
  EXPECT_FALSE(d.sampler.params.has("targetspp"));
  EXPECT_EQ(requested_spp(d), 0);
  expect_builds(d);
}

TEST(Overrides, NewCriterionDropsTheOldCriterionsParameters) {
  SceneDescription d = scene_with(
      "Sampler \"adaptive\" \"string criterion\" \"cc\" \"string channels\" \"luminance\" "
      "\"float epsilon\" 0.2 \"integer maxspp\" 128");
  SceneOverrides o;
  o.criterion = "kl";
  apply_overrides(d, o);
  EXPECT_FALSE(d.sampler.params.has("channels"));      // cc's only
  expect_number(d.sampler, "epsilon", ParamType::Float, 0.2);  // kl's too
  expect_number(d.sampler, "maxspp", ParamType::Integer, 128);  // the sampler's
  expect_builds(d);
}

TEST(Overrides, SppAndQuickOfAnAdaptiveSamplerChangeItsTarget) {
  SceneDescription d = scene_with("Sampler \"adaptive\" \"float targetspp\" 60");
  SceneOverrides o;
  o.spp = 64;
  o.quick = true;
  apply_overrides(d, o);
  expect_number(d.sampler, "targetspp", ParamType::Float, 4);
  EXPECT_FALSE(d.sampler.params.has("pixelsamples"));
}

TEST(Overrides, ParamIsTypedAsInAScene) {
  SceneDescription d = scene_with("Sampler \"adaptive\"");
  SceneOverrides o;
  o.params = {{"integer maxspp", {"256"}},
              {"float threshold", {"-1e-2"}},
              {"string base", {"halton"}},
              {"bool flag", {"true", "false"}},
              {"color c", {"1", "0.5", "2"}}};
  apply_overrides(d, o);
  expect_number(d.sampler, "maxspp", ParamType::Integer, 256);
  expect_number(d.sampler, "threshold", ParamType::Float, -0.01);
  expect_string(d.sampler, "base", "halton");
  EXPECT_EQ(param(d.sampler, "flag").bools, (std::vector<bool>{true, false}));
  EXPECT_EQ(param(d.sampler, "c").type, ParamType::RGB);
  EXPECT_EQ(param(d.sampler, "c").numbers, (std::vector<double>{1, 0.5, 2}));
  EXPECT_EQ(param(d.sampler, "c").loc.to_string(), "<command line>");
}

TEST(Overrides, BadParamsAreErrors) {
  SceneDescription d = scene_with("Sampler \"adaptive\"");
  auto error = [&](const std::string& decl, std::vector<std::string> values) {
    SceneOverrides o;
    o.params = {{decl, std::move(values)}};
    return error_of(d, o);
  };
  EXPECT_EQ(error("flaot x", {"1"}),
            "<command line>: error: --param \"flaot x\": unknown parameter type 'flaot'");
  EXPECT_EQ(error("float", {"1"}),
            "<command line>: error: --param \"float\": the declaration must be \"type name\"");
  EXPECT_EQ(error("float x y", {"1"}),
            "<command line>: error: --param \"float x y\": the declaration must be \"type name\"");
  EXPECT_EQ(error("float x", {}), "<command line>: error: --param \"float x\" needs at least one value");
  EXPECT_EQ(error("integer n", {"1.5"}),
            "<command line>: error: --param \"integer n\": '1.5' is not an integer");
  EXPECT_EQ(error("integer n", {"3000000000"}),
            "<command line>: error: --param \"integer n\": '3000000000' is not an integer");
  EXPECT_EQ(error("float x", {"0.1x"}),
            "<command line>: error: --param \"float x\": '0.1x' is not a number");
  EXPECT_EQ(error("integer n", {"inf"}),
            "<command line>: error: --param \"integer n\": 'inf' is not an integer");
  EXPECT_EQ(error("float x", {"nan"}),
            "<command line>: error: --param \"float x\": 'nan' is not a number");
  EXPECT_EQ(error("bool b", {"yes"}),
            "<command line>: error: --param \"bool b\": 'yes' is not true or false");
  EXPECT_EQ(error("rgb c", {"1", "2"}),
            "<command line>: error: --param \"rgb c\" needs a multiple of 3 values, has 2");
  EXPECT_EQ(error("point2 p", {"1", "2", "3"}),
            "<command line>: error: --param \"point2 p\" needs a multiple of 2 values, has 3");
}

TEST(Overrides, AdaptiveFlagsNeedTheAdaptiveSampler) {
  SceneDescription d = scene_with("Sampler \"sobol\"");
  SceneOverrides o;
  o.threshold = 0.1f;
  EXPECT_EQ(error_of(d, o),
            "<command line>: error: --threshold sets a parameter of the adaptive sampler, which the "
            "scene does not use (add --sampler adaptive)");
  o.sampler = "adaptive";
  EXPECT_EQ(error_of(d, o), "(no error)");
}

TEST(Overrides, ConflictingAndUnknownFlagsAreErrors) {
  SceneDescription d = scene_with("Sampler \"adaptive\"");
  SceneOverrides both;
  both.threshold = 0.1f;
  both.targetspp = 60;
  EXPECT_EQ(error_of(d, both), "<command line>: error: --threshold and --targetspp exclude each other");
  SceneOverrides spp;
  spp.spp = 16;
  spp.targetspp = 60;
  EXPECT_EQ(error_of(d, spp),
            "<command line>: error: --spp and --targetspp both set the adaptive sampler's targetspp");
  SceneOverrides low;
  low.targetspp = 0.5f;
  EXPECT_EQ(error_of(d, low), "<command line>: error: --targetspp must be at least 1");
  SceneOverrides criterion;
  criterion.criterion = "entropy";
  EXPECT_EQ(error_of(d, criterion).rfind(
                "<command line>: error: --criterion: unknown criterion 'entropy'; available: ", 0),
            0u);
  SceneOverrides sampler;
  sampler.sampler = "magic";
  std::string e = error_of(d, sampler);
  EXPECT_EQ(e.rfind("<command line>: error: --sampler: unknown sampler 'magic'; available: ", 0), 0u);
  EXPECT_NE(e.find("stratified"), std::string::npos) << e;
}

TEST(Overrides, MapsTurnOnTheFilmsWritemaps) {
  SceneDescription d = scene_with("Sampler \"adaptive\"");
  SceneOverrides o;
  o.maps = true;
  apply_overrides(d, o);
  EXPECT_EQ(param(d.film, "writemaps").type, ParamType::Bool);
  EXPECT_EQ(param(d.film, "writemaps").bools, std::vector<bool>{true});
}

}  // namespace
}  // namespace entropic

namespace entropic {
namespace {

TEST(IntegratorOverrides, RadiosityFlagsSetItsParameters) {
  SceneDescription d = scene_with("Integrator \"path\" \"integer maxdepth\" 3");
  SceneOverrides o;
  o.integrator = "radiosity";
  o.oracle = "tp";
  o.lines = 4;
  o.rays = 5000;
  o.epsilon = 0.25f;
  o.seed = 9;
  apply_overrides(d, o);
  EXPECT_EQ(d.integrator.name, "radiosity");
  EXPECT_FALSE(d.integrator.params.has("maxdepth"));  // the new integrator does not declare it
  expect_string(d.integrator, "oracle", "tp");
  expect_number(d.integrator, "lines", ParamType::Integer, 4);
  expect_number(d.integrator, "rays", ParamType::Integer, 5000);
  expect_number(d.integrator, "epsilon", ParamType::Float, 0.25);
  expect_number(d.integrator, "seed", ParamType::Integer, 9);

  SceneOverrides target;
  target.targetelements = 700;  // replaces epsilon
  apply_overrides(d, target);
  EXPECT_FALSE(d.integrator.params.has("epsilon"));
  expect_number(d.integrator, "targetelements", ParamType::Integer, 700);
}

TEST(IntegratorOverrides, ParamGoesToThePluginThatDeclaresIt) {
  SceneDescription d = scene_with("Integrator \"radiosity\"\nSampler \"halton\"");
  SceneOverrides o;
  o.params = {{"string shading", {"flat"}},  // the integrator's
              {"integer lines", {"3"}},      // its oracle's
              {"integer seed", {"5"}},       // both declare it
              {"string randomization", {"none"}}};  // the sampler's
  apply_overrides(d, o);
  expect_string(d.integrator, "shading", "flat");
  expect_number(d.integrator, "lines", ParamType::Integer, 3);
  expect_number(d.integrator, "seed", ParamType::Integer, 5);
  expect_number(d.sampler, "seed", ParamType::Integer, 5);
  expect_string(d.sampler, "randomization", "none");
  EXPECT_FALSE(d.integrator.params.has("randomization"));
  EXPECT_FALSE(d.sampler.params.has("shading"));
}

// Without an Integrator, overrides follow path's parameters, although a scene with media
// renders with volpath: right only while the two declare the same parameters.
TEST(IntegratorOverrides, PathStandsForTheMediaDefaultVolpath) {
  auto names = [](const char* integrator) {
    std::vector<std::string> v;
    for (const ParamSpec& p : integrator_registry().info(integrator)->params) v.push_back(p.name);
    return v;
  };
  EXPECT_EQ(names("path"), names("volpath"));
}

TEST(IntegratorOverrides, RadiosityFlagsWithAnotherIntegratorAreErrors) {
  SceneDescription d = scene_with("");
  SceneOverrides o;
  o.rays = 10;
  EXPECT_EQ(error_of(d, o), "<command line>: error: --rays sets a parameter of the radiosity "
                            "integrator, which the scene does not use (add --integrator radiosity)");
  SceneOverrides both;
  both.integrator = "radiosity";
  both.epsilon = 1;
  both.targetelements = 5;
  EXPECT_EQ(error_of(d, both),
            "<command line>: error: --epsilon and --targetelements exclude each other");
  SceneOverrides unknown;
  unknown.integrator = "radiosty";
  EXPECT_NE(error_of(d, unknown).find("--integrator: unknown integrator 'radiosty'; available: "),
            std::string::npos);
}

}  // namespace
}  // namespace entropic
