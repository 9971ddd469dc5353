#include "core/color.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace entropic {
namespace {

// One asymmetric Gaussian lobe of the Wyman-Sloan-Shirley fit.
float lobe(float nm, float mu, float sigma_left, float sigma_right) {
  float t = (nm - mu) / (nm < mu ? sigma_left : sigma_right);
  return std::exp(-0.5f * t * t);
}

constexpr float kLambdaMin = 360, kLambdaMax = 830;

// Projects a spectrum (a callable of nm) on the CMFs with 1 nm steps, unnormalised.
template <typename F>
RGB project(F&& spectrum) {
  double x = 0, y = 0, z = 0;
  for (float nm = kLambdaMin; nm <= kLambdaMax; nm += 1) {
    double s = spectrum(nm);
    x += s * cie_x(nm);
    y += s * cie_y(nm);
    z += s * cie_z(nm);
  }
  return xyz_to_linear_srgb(x, y, z);
}

// RGB of the constant spectrum 1; dividing by it makes constant spectra grey.
const RGB& white_rgb() {
  static const RGB white = project([](float) { return 1.0; });
  return white;
}

struct NamedSpectrum {
  const char* name;
  RGB value;
};

// Optical constants at roughly 630, 532 and 465 nm (published measurements of the pure metals
// and Schott glass catalogue indices n_d at 587.6 nm); RGB approximations, not the spectra.
// pbrt-v4's "glass-F5", "glass-F10" and "glass-F11" hold the dense flints SF5, SF10 and SF11,
// so those names get SF5's, SF10's and SF11's n_d.
const NamedSpectrum kNamed[] = {
    {"metal-Cu-eta", {0.200f, 0.924f, 1.102f}},   {"metal-Cu-k", {3.912f, 2.452f, 2.142f}},
    {"metal-Au-eta", {0.143f, 0.374f, 1.442f}},   {"metal-Au-k", {3.983f, 2.385f, 1.603f}},
    {"metal-Ag-eta", {0.155f, 0.117f, 0.138f}},   {"metal-Ag-k", {4.828f, 3.122f, 2.147f}},
    {"metal-Al-eta", {1.657f, 0.880f, 0.521f}},   {"metal-Al-k", {9.224f, 6.270f, 4.837f}},
    {"metal-CuZn-eta", {0.444f, 0.527f, 1.094f}}, {"metal-CuZn-k", {3.695f, 2.765f, 1.829f}},
    {"metal-MgO-eta", {1.732f, 1.738f, 1.745f}},  {"metal-MgO-k", {0.0f, 0.0f, 0.0f}},
    {"metal-TiO2-eta", {2.874f, 2.964f, 3.100f}}, {"metal-TiO2-k", {0.0f, 0.0f, 0.0f}},
    {"glass-BK7", RGB(1.5168f)},                  {"glass-BAF10", RGB(1.6700f)},
    {"glass-FK51A", RGB(1.4866f)},                {"glass-LASF9", RGB(1.8503f)},
    {"glass-F5", RGB(1.6727f)},                   {"glass-F10", RGB(1.7283f)},
    {"glass-F11", RGB(1.7847f)},                  {"stdillum-D65", RGB(1.0f)},
    {"stdillum-E", RGB(1.0f)},
    {"stdillum-A", RGB(0.0f)},  // computed from the 2856 K blackbody below
};

}  // namespace

// The sRGB (IEC 61966-2-1) XYZ -> linear RGB matrix for the D65 white.
RGB xyz_to_linear_srgb(double x, double y, double z) {
  return RGB(float(3.2404542 * x - 1.5371385 * y - 0.4985314 * z),
             float(-0.9692660 * x + 1.8760108 * y + 0.0415560 * z),
             float(0.0556434 * x - 0.2040259 * y + 1.0572252 * z));
}

float cie_x(float nm) {
  return 1.056f * lobe(nm, 599.8f, 37.9f, 31.0f) + 0.362f * lobe(nm, 442.0f, 16.0f, 26.7f) -
         0.065f * lobe(nm, 501.1f, 20.4f, 26.2f);
}
float cie_y(float nm) {
  return 0.821f * lobe(nm, 568.8f, 46.9f, 40.5f) + 0.286f * lobe(nm, 530.9f, 16.3f, 31.1f);
}
float cie_z(float nm) {
  return 1.217f * lobe(nm, 437.0f, 11.8f, 36.0f) + 0.681f * lobe(nm, 459.0f, 26.0f, 13.8f);
}

double planck(double nm, double kelvin) {
  if (kelvin <= 0) return 0;
  constexpr double c = 299792458.0, h = 6.62606957e-34, kb = 1.3806488e-23;
  double l = nm * 1e-9;
  return (2 * h * c * c) / (std::pow(l, 5) * (std::exp((h * c) / (l * kb * kelvin)) - 1));
}

RGB blackbody_rgb(float kelvin) {
  if (!(kelvin > 0)) throw std::invalid_argument("blackbody temperature must be positive");
  double peak_nm = 2.8977721e-3 / kelvin * 1e9;  // Wien's displacement law
  double peak = planck(peak_nm, kelvin);
  return project([&](float nm) { return planck(nm, kelvin) / peak; }) / white_rgb();
}

RGB spectrum_to_rgb(std::span<const float> lambda, std::span<const float> values) {
  if (lambda.empty() || lambda.size() != values.size())
    throw std::invalid_argument("a spectrum needs (wavelength, value) pairs");
  for (size_t i = 1; i < lambda.size(); ++i)
    if (!(lambda[i] > lambda[i - 1]))
      throw std::invalid_argument("spectrum wavelengths must increase");
  auto at = [&](float nm) -> double {
    if (nm <= lambda.front()) return values.front();
    if (nm >= lambda.back()) return values.back();
    size_t i = 1;
    while (lambda[i] < nm) ++i;
    float t = (nm - lambda[i - 1]) / (lambda[i] - lambda[i - 1]);
    return (1 - t) * values[i - 1] + t * values[i];
  };
  return project(at) / white_rgb();
}

std::optional<RGB> named_spectrum_rgb(const std::string& name) {
  if (name == "stdillum-A") return blackbody_rgb(2856.0f);
  for (const auto& n : kNamed)
    if (name == n.name) return n.value;
  return std::nullopt;
}

std::string named_spectrum_list() {
  std::vector<std::string> names;
  for (const auto& n : kNamed) names.push_back(n.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace entropic
