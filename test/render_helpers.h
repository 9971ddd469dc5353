// Renders scene text in memory for the end-to-end tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "builder/build.h"
#include "cli_helpers.h"
#include "image/image.h"
#include "integrators/integrator.h"
#include "mgf/pbrt_writer.h"
#include "parser/parser.h"
#include "parser/scene_builder.h"

namespace entropic::test {

// Builds and renders a description quietly; returns the film's image.
inline Image render_description(const SceneDescription& d) {
  BuiltScene built = build_scene(d);
  RenderOptions options;
  options.quiet = true;
  built.integrator->render(built.scene, options);
  return built.scene.film->image();
}

inline Image render_scene_text(const std::string& text, const std::string& name = "test.pbrt") {
  return render_description(read_scene_string(text, name));
}

// The description of a scene file with its film resolution and samples per pixel replaced.
inline SceneDescription read_file_at(const std::string& path, int width, int height, int spp,
                                     const ImportOptions& options = {}) {
  SceneDescription d = read_scene_file(path, options);
  d.film.params.set_int("xresolution", width);
  d.film.params.set_int("yresolution", height);
  d.sampler.params.set_int("pixelsamples", spp);
  return d;
}

inline Image render_file(const std::string& path, int width, int height, int spp,
                         const ImportOptions& options = {}) {
  return render_description(read_file_at(path, width, height, spp, options));
}

// Writes the scene file `in` as pbrt-v4 (+ PLY) at `out`, as `entropic convert` does.
inline void convert_scene(const std::string& in, const std::string& out,
                          const ImportOptions& options = {}) {
  PbrtWriter writer(out);
  parse_file(in, writer, options);
}

// Same size, channels and every value bit for bit.
inline ::testing::AssertionResult images_identical(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels())
    return ::testing::AssertionFailure() << "the images differ in size or channels";
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < a.channel_count(); ++c)
        if (a.at(x, y, c) != b.at(x, y, c))
          return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") channel " << c
                                               << ": " << a.at(x, y, c) << " vs " << b.at(x, y, c);
  return ::testing::AssertionSuccess();
}

inline RGB mean_rgb(const Image& image) {
  double s[3] = {0, 0, 0};
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int c = 0; c < 3; ++c) s[c] += image.at(x, y, c);
  double n = double(image.width()) * image.height();
  return RGB(float(s[0] / n), float(s[1] / n), float(s[2] / n));
}

// The image mean and its standard error from the pixels' scatter (pixels are independent).
struct MeanAndError {
  RGB mean, error;
};
inline MeanAndError mean_and_error(const Image& image) {
  RGB m = mean_rgb(image);
  double s2[3] = {0, 0, 0};
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int c = 0; c < 3; ++c) s2[c] += std::pow(image.at(x, y, c) - m[c], 2);
  double n = double(image.width()) * image.height();
  RGB e;
  for (int c = 0; c < 3; ++c) e[c] = float(std::sqrt(s2[c] / (n - 1) / n));
  return {m, e};
}

inline void expect_near_rgb(const Image& image, const RGB& expected, const std::string& what) {
  MeanAndError r = mean_and_error(image);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(r.mean[c], expected[c], 5 * r.error[c] + 2e-3f * expected[c])
        << what << ", channel " << c << " (standard error " << r.error[c] << ")";
}

}  // namespace entropic::test
