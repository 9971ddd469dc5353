// Choosing one light per light sample. The uniform and power samplers ignore the point being
// lit (Walker's alias method: O(1)); the BVH sampler (lights/bvh_light_sampler.h) chooses by
// an estimate of each light's contribution at the point. Built once per render.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "lights/light.h"

namespace entropic {

struct SampledLight {
  const Light* light;
  float pmf;  // probability of having chosen it
};

class LightSampler {
 public:
  virtual ~LightSampler() = default;
  // A light for lighting the point `ctx`; nullopt when no light can reach it. An integrator's
  // MIS weight of a light found by BSDF sampling asks pmf() with the same context.
  virtual std::optional<SampledLight> sample(const LightSampleContext& ctx, float u) const = 0;
  virtual float pmf(const LightSampleContext& ctx, const Light* light) const = 0;  // 0: not here
  // Without a point to light (the start of light subpaths, and bdpt's light vertices).
  virtual std::optional<SampledLight> sample(float u) const = 0;
  virtual float pmf(const Light* light) const = 0;
};

// Chooses lights[i] with probability weights[i] / sum(weights), whatever the context;
// uniformly if every weight is zero. Weights must be non-negative and finite (others count as
// zero).
class AliasLightSampler final : public LightSampler {
 public:
  AliasLightSampler(std::vector<const Light*> lights, std::span<const float> weights);

  std::optional<SampledLight> sample(const LightSampleContext&, float u) const override {
    return sample(u);
  }
  float pmf(const LightSampleContext&, const Light* light) const override { return pmf(light); }
  std::optional<SampledLight> sample(float u) const override;  // nullopt when there are no lights
  float pmf(const Light* light) const override;                // 0 for a light not in the sampler

 private:
  // One cell of the alias table (Vose, "A linear algorithm for generating random numbers with
  // a given distribution", 1991): keep the cell's own light with probability `keep`.
  struct Cell {
    float keep;
    int alias;
  };

  std::vector<const Light*> lights_;
  std::vector<float> pmf_;
  std::vector<Cell> cells_;
  std::unordered_map<const Light*, int> index_;
};

// By power: each light's weight is the luminance of its emitted power.
std::unique_ptr<AliasLightSampler> make_power_light_sampler(
    const std::vector<std::shared_ptr<Light>>& lights);

// `kind` is pbrt-v4's "lightsampler" name: "uniform", "power" or "bvh". Throws
// std::invalid_argument, naming the valid ones, for other names.
std::unique_ptr<LightSampler> make_light_sampler(
    const std::string& kind, const std::vector<std::shared_ptr<Light>>& lights);

}  // namespace entropic
