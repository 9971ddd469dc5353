#include "lights/light_sampler.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "lights/bvh_light_sampler.h"

namespace entropic {

AliasLightSampler::AliasLightSampler(std::vector<const Light*> lights,
                                     std::span<const float> weights)
    : lights_(std::move(lights)), pmf_(lights_.size()), cells_(lights_.size()) {
  if (weights.size() != lights_.size())
    throw std::invalid_argument("AliasLightSampler: one weight per light is needed");
  size_t n = lights_.size();
  for (size_t i = 0; i < n; ++i) index_[lights_[i]] = int(i);
  if (n == 0) return;

  double total = 0;
  for (size_t i = 0; i < n; ++i) {
    float w = weights[i];
    pmf_[i] = (std::isfinite(w) && w > 0) ? w : 0;
    total += pmf_[i];
  }
  for (float& p : pmf_) p = total > 0 ? float(p / total) : 1.0f / n;

  // Cells start at n * pmf; under-full cells are topped up by over-full ones.
  std::vector<double> fill(n);
  std::vector<int> small, large;
  for (size_t i = 0; i < n; ++i) {
    fill[i] = double(pmf_[i]) * n;
    (fill[i] < 1 ? small : large).push_back(int(i));
  }
  while (!small.empty() && !large.empty()) {
    int s = small.back(), l = large.back();
    small.pop_back();
    cells_[s] = Cell{float(fill[s]), l};
    fill[l] -= 1 - fill[s];
    if (fill[l] < 1) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // What is left is full up to rounding.
  for (int i : small) cells_[i] = Cell{1, i};
  for (int i : large) cells_[i] = Cell{1, i};
}

std::optional<SampledLight> AliasLightSampler::sample(float u) const {
  if (lights_.empty()) return std::nullopt;
  size_t n = cells_.size();
  float scaled = u * n;
  size_t i = std::min(size_t(scaled), n - 1);
  float remainder = scaled - i;
  int chosen = remainder < cells_[i].keep ? int(i) : cells_[i].alias;
  return SampledLight{lights_[chosen], pmf_[chosen]};
}

float AliasLightSampler::pmf(const Light* light) const {
  auto it = index_.find(light);
  return it == index_.end() ? 0 : pmf_[it->second];
}

namespace {

std::unique_ptr<AliasLightSampler> weighted(const std::vector<std::shared_ptr<Light>>& lights,
                                            bool by_power) {
  std::vector<const Light*> pointers;
  std::vector<float> weights;
  for (const auto& light : lights) {
    pointers.push_back(light.get());
    weights.push_back(by_power ? light->phi().luminance() : 1.0f);
  }
  return std::make_unique<AliasLightSampler>(std::move(pointers), weights);
}

}  // namespace

std::unique_ptr<AliasLightSampler> make_power_light_sampler(
    const std::vector<std::shared_ptr<Light>>& lights) {
  return weighted(lights, true);
}

std::unique_ptr<LightSampler> make_light_sampler(
    const std::string& kind, const std::vector<std::shared_ptr<Light>>& lights) {
  if (kind == "bvh") return std::make_unique<BvhLightSampler>(lights);
  if (kind != "power" && kind != "uniform")
    throw std::invalid_argument(
        fmt::format("unknown light sampler '{}'; valid: uniform, power, bvh", kind));
  return weighted(lights, kind == "power");
}

}  // namespace entropic
