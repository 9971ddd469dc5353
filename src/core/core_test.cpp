#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/color.h"
#include "core/error.h"
#include "core/file_path.h"
#include "core/memory.h"
#include "core/param_dict.h"
#include "core/registry.h"
#include "core/sampling.h"
#include "core/test_params.h"
#include "core/transform.h"

namespace entropic {
namespace {

TEST(ParamDict, TypedLookupAndDefaults) {
  ParamDict d({number_param(ParamType::Float, "radius", {2.5}, 3),
               number_param(ParamType::Integer, "n", {7}, 4)});
  EXPECT_FLOAT_EQ(d.get_float("radius", 1), 2.5f);
  EXPECT_EQ(d.get_int("n", 1), 7);
  EXPECT_EQ(d.get_int("missing", 42), 42);
  EXPECT_NO_THROW(d.report_unused());
}

TEST(ParamDict, WrongTypeReportsLocation) {
  ParamDict d({number_param(ParamType::Float, "pixelsamples", {16}, 9)});
  try {
    d.get_int("pixelsamples", 1);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(),
                 "s.pbrt:9:5: error: parameter 'pixelsamples' has type float; expected integer");
  }
}

TEST(ParamDict, UnusedParameterListsValidNames) {
  PluginInfo info{"sampler", "halton", "", {{"pixelsamples", "integer", "16", ""}}};
  ParamDict d({number_param(ParamType::Integer, "pixelsampels", {16}, 2)});
  d.bind_schema(&info);
  try {
    d.report_unused();
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(),
                 "s.pbrt:2:5: error: unknown parameter 'pixelsampels' for sampler 'halton'; "
                 "valid parameters: \"integer pixelsamples\"");
  }
}

TEST(ParamDict, SchemaCatchesUndeclaredLookupsAndDefaultDrift) {
  PluginInfo info{"sampler", "x", "", {{"pixelsamples", "integer", "16", ""}}};
  ParamDict d;
  d.bind_schema(&info);
  EXPECT_THROW(d.get_int("other", 1), std::logic_error);
  EXPECT_THROW(d.get_int("pixelsamples", 8), std::logic_error);
  EXPECT_EQ(d.get_int("pixelsamples", 16), 16);
}

TEST(ParamDict, TakeUndeclaredForwardsTheRest) {
  PluginInfo info{"sampler", "adaptive", "", {{"scheme", "string", "batch", ""}}};
  ParamDict d({number_param(ParamType::Float, "epsilon", {0.5}, 2),
               number_param(ParamType::Integer, "maxspp", {64}, 3),
               number_param(ParamType::Float, "delta", {0.9}, 4)},
              FileLoc{source_file("s.pbrt"), 1, 1});
  EXPECT_THROW(d.take_undeclared(), std::logic_error);  // no schema bound
  info.params.push_back({"maxspp", "integer", "512", ""});
  d.bind_schema(&info);
  ParamDict rest = d.take_undeclared();
  ASSERT_EQ(rest.parameters().size(), 2u);
  EXPECT_EQ(rest.parameters()[0].name, "epsilon");
  EXPECT_EQ(rest.parameters()[1].name, "delta");
  EXPECT_EQ(rest.loc().line, 1);
  EXPECT_FALSE(rest.parameters()[0].used);  // the receiving plugin must still read them
  // Here only the declared "maxspp" is left unread.
  try {
    d.report_unused();
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "s.pbrt:3:5: error: parameter 'maxspp' is not used by sampler "
                           "'adaptive' with these settings");
  }
  EXPECT_FLOAT_EQ(rest.get_float("epsilon", 1), 0.5f);
  EXPECT_THROW(rest.report_unused(), SceneError);  // "delta" unread by the receiver
}

// Each distinct warning is shown once, and after kMaxDistinctWarnings of them there is one line
// saying so and no more (the texts are remembered: a bound keeps that memory bounded).
TEST(Warnings, EachOnceAndBoundedInNumber) {
  const FileLoc loc{source_file("w.pbrt"), 3, 5};
  testing::internal::CaptureStderr();
  warning(loc, "first");
  warning(loc, "first");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "w.pbrt:3:5: warning: first\n");
  testing::internal::CaptureStderr();
  for (size_t i = 1; i < kMaxDistinctWarnings + 5; ++i) warning(loc, fmt::format("number {}", i));
  std::string shown = testing::internal::GetCapturedStderr();
  EXPECT_EQ(size_t(std::count(shown.begin(), shown.end(), '\n')), kMaxDistinctWarnings);
  EXPECT_NE(shown.find("w.pbrt:3:5: warning: number 9999\n"), std::string::npos);
  EXPECT_EQ(shown.find("number 10000"), std::string::npos);
  EXPECT_TRUE(shown.ends_with("warning: 10000 different warnings shown; no more will be\n"))
      << shown.substr(shown.size() - 200);
}

// A file read many times is one input file (a fuzzer reads the same name millions of times).
TEST(InputFiles, EachPathOnceSorted) {
  note_input_file("b.png");
  note_input_file("a.pbrt");
  note_input_file("b.png");
  std::vector<std::string> files = input_files();  // (other tests of this process may add some)
  EXPECT_EQ(std::count(files.begin(), files.end(), "b.png"), 1);
  EXPECT_EQ(std::count(files.begin(), files.end(), "a.pbrt"), 1);
  EXPECT_TRUE(std::is_sorted(files.begin(), files.end()));
}

TEST(Transform, InverseAndLookAt) {
  Transform t = Transform::translate({1, 2, 3}) * Transform::rotate(30, {0, 1, 1}) *
                Transform::scale(2, 3, 4);
  Point3 p(0.3f, -1.2f, 5);
  Point3 q = t.inverse().point(t.point(p));
  EXPECT_NEAR(q.x, p.x, 1e-5);
  EXPECT_NEAR(q.y, p.y, 1e-5);
  EXPECT_NEAR(q.z, p.z, 1e-5);
  // pbrt's LookAt: the camera looks down +z of camera space.
  Transform w2c = Transform::look_at({0, 1, 6.8f}, {0, 1, 0}, {0, 1, 0});
  Vec3 ahead = w2c.inverse().vector({0, 0, 1});
  EXPECT_NEAR(ahead.z, -1, 1e-6);
  EXPECT_FALSE(Transform::scale(1, 1, 1).swaps_handedness());
  EXPECT_TRUE(Transform::scale(-1, 1, 1).swaps_handedness());
}

TEST(Color, ConstantSpectrumIsGreyAndBlackbodyOrdering) {
  std::vector<float> l{300, 900}, v{0.5f, 0.5f};
  RGB c = spectrum_to_rgb(l, v);
  EXPECT_NEAR(c.r, 0.5f, 1e-5);
  EXPECT_NEAR(c.g, 0.5f, 1e-5);
  EXPECT_NEAR(c.b, 0.5f, 1e-5);
  // A 2700 K source is reddish, a 10000 K source bluish.
  RGB warm = blackbody_rgb(2700), cool = blackbody_rgb(10000);
  EXPECT_GT(warm.r / warm.b, 1.5f);
  EXPECT_LT(cool.r / cool.b, 1.0f);
  // Wien's law: the 5800 K spectrum peaks near 500 nm.
  EXPECT_GT(planck(500, 5800), planck(400, 5800));
  EXPECT_GT(planck(500, 5800), planck(700, 5800));
}

// pbrt-v4 rejects a spectrum of one number ("Found odd number of values"): numbers are
// (wavelength, value) pairs.
TEST(ParamDict, SpectrumNumbersComeInWavelengthValuePairs) {
  ParamDict pairs({number_param(ParamType::Spectrum, "eta", {300, 1.5, 800, 1.5}, 2)});
  EXPECT_NEAR(pairs.get_rgb("eta")->g, 1.5f, 1e-5);
  auto error_of = [](std::vector<double> values) -> std::string {
    try {
      ParamDict({number_param(ParamType::Spectrum, "eta", std::move(values), 3)}).get_rgb("eta");
    } catch (const SceneError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string pairs_needed =
      " values for 'eta': a spectrum takes (wavelength, value) pairs, a named spectrum or a file";
  EXPECT_EQ(error_of({1.5}), "s.pbrt:3:5: error: found an odd number of" + pairs_needed);
  EXPECT_EQ(error_of({300, 1.5, 800}), "s.pbrt:3:5: error: found an odd number of" + pairs_needed);
  EXPECT_EQ(error_of({}), "s.pbrt:3:5: error: found no" + pairs_needed);
}

// A spectrum file holds the same pairs, with comments and commas, beside the scene file that
// names it; it gives the colour the same numbers give inline.
TEST(ParamDict, SpectrumFilesHoldThePairsBesideTheScene) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("entropic-spd-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream((dir / "red.spd").string()) << "# a red\n400 0.1, 550 0.2\n\n700 0.9 # end\n";
  std::ofstream((dir / "bad.spd").string()) << "400 0.1\n550 1e99\n";
  FileLoc at = test_file_loc((dir / "s.pbrt").string(), 4, 7);
  auto file_rgb = [&](const std::string& file) {
    return ParamDict({make_string_param(ParamType::Spectrum, "kd", {file}, at)}).get_rgb("kd");
  };
  RGB inline_rgb =
      *ParamDict({number_param(ParamType::Spectrum, "kd", {400, 0.1, 550, 0.2, 700, 0.9})})
           .get_rgb("kd");
  EXPECT_EQ(*file_rgb("red.spd"), inline_rgb);
  try {
    file_rgb("bad.spd");
    ADD_FAILURE();
  } catch (const SceneError& e) {  // 1e99 does not fit in a float
    EXPECT_EQ(std::string(e.what()), at.to_string() + ": error: spectrum file '" +
                                         (dir / "bad.spd").string() +
                                         "' line 2: '1e99' is not a finite number");
  }
  std::filesystem::remove_all(dir);
}

TEST(Sampling, PiecewiseConstant1DInvertsItsCdf) {
  std::vector<float> f{1, 3, 0, 4};
  PiecewiseConstant1D d(f);
  EXPECT_FLOAT_EQ(d.integral(), 2.0f);
  float pdf;
  int off;
  float x = d.sample(0.5f, &pdf, &off);  // cdf: 0, .125, .5, .5, 1
  EXPECT_EQ(off, 3);
  EXPECT_FLOAT_EQ(x, 0.75f);
  EXPECT_FLOAT_EQ(pdf, 2.0f);
  EXPECT_FLOAT_EQ(d.pdf(0.6f), 0.0f);
}

// ENTROPIC_MEMORY_LIMIT_MB replaces 80% of the physical memory as the bound, and a value that
// is not a positive number is an error naming it.
TEST(Memory, TheLimitFromTheEnvironmentReplacesThePhysicalMemory) {
  ASSERT_EQ(unsetenv("ENTROPIC_MEMORY_LIMIT_MB"), 0);
  EXPECT_FALSE(memory_shortfall(512.0 * (1 << 20)));  // every machine this runs on has 640 MiB
  ASSERT_EQ(setenv("ENTROPIC_MEMORY_LIMIT_MB", "256", 1), 0);
  EXPECT_FALSE(memory_shortfall(256.0 * (1 << 20)));
  EXPECT_EQ(memory_shortfall(512.0 * (1 << 20)).value_or(""),
            "about 0.5 GiB, more than the 0.2 GiB ENTROPIC_MEMORY_LIMIT_MB allows");
  for (const char* bad : {"", "0", "-5", "12x", "nan", "inf"}) {
    ASSERT_EQ(setenv("ENTROPIC_MEMORY_LIMIT_MB", bad, 1), 0);
    EXPECT_THROW(memory_shortfall(1), std::runtime_error) << bad;
  }
  unsetenv("ENTROPIC_MEMORY_LIMIT_MB");
}

}  // namespace
}  // namespace entropic

namespace entropic {
namespace {

TEST(Sampling, PiecewiseConstant1DGuidedSearchMatchesTheCdfEverywhere) {
  // Cells of very different sizes, some empty, so the guide often starts cells early.
  std::vector<float> f{0, 5, 0, 0, 1, 0.001f, 7, 0, 2};
  PiecewiseConstant1D d(f);
  for (int i = 0; i < 10000; ++i) {
    float u = i / 10000.0f;
    int off;
    float x = d.sample(u, nullptr, &off);
    EXPECT_GT(f[off], 0) << u;
    EXPECT_GE(x, off / 9.0f - 1e-6f);
    EXPECT_LE(x, (off + 1) / 9.0f + 1e-6f);
    // The cell's cdf interval contains u.
    float below = 0;
    for (int j = 0; j < off; ++j) below += f[j];
    EXPECT_LE(below / 15.001f, u + 1e-6f);
    EXPECT_GT((below + f[off]) / 15.001f, u - 1e-6f);
  }
}



// Allocation failures become errors at the directive: std::bad_alloc, and std::length_error
// from a container asked for more than it can hold (reserve past max_size() throws it before
// allocating anything).
TEST(Memory, AllocationFailuresAreErrorsAtTheDirective) {
  FileLoc at{source_file("scene.pbrt"), 3, 1};
  auto message_of = [&](auto make) {
    try {
      reporting_out_of_memory(at, "building the thing", make);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message_of([]() -> int { throw std::bad_alloc(); }),
            "scene.pbrt:3:1: error: out of memory while building the thing");
  EXPECT_EQ(message_of([] {
              std::vector<double> v;
              v.reserve(v.max_size() + 1);
              return v.size();
            }),
            "scene.pbrt:3:1: error: out of memory while building the thing");
  EXPECT_EQ(reporting_out_of_memory(at, "adding", [] { return 2 + 3; }), 5);
  EXPECT_THROW(reporting_out_of_memory(at, "failing", []() -> int { throw std::logic_error("x"); }),
               std::logic_error);  // anything else passes through
}


}  // namespace
}  // namespace entropic
