// "bvh": pbrt-v4's default light sampler (its BVHLightSampler; Conty Estevez and Kulla 2018,
// "Importance sampling of many lights with adaptive tree splitting"). A binary tree over the
// lights' bounds (lights/light_bounds.h), descended at each point to light by choosing a
// child in proportion to its importance there, so that lights far away, facing away or
// dim are rarely chosen and lights that cannot reach the point never are. Lights at infinity
// are chosen apart, uniformly, with probability (their number) / (their number + 1).
#pragma once

#include <unordered_map>

#include "lights/light_sampler.h"

namespace entropic {

class BvhLightSampler final : public LightSampler {
 public:
  explicit BvhLightSampler(const std::vector<std::shared_ptr<Light>>& lights);

  std::optional<SampledLight> sample(const LightSampleContext& ctx, float u) const override;
  float pmf(const LightSampleContext& ctx, const Light* light) const override;
  // Without a point the tree has nothing to weigh: by power, as the "power" sampler.
  std::optional<SampledLight> sample(float u) const override { return by_power_->sample(u); }
  float pmf(const Light* light) const override { return by_power_->pmf(light); }

  size_t node_count() const { return nodes_.size(); }

 private:
  struct Node {
    LightBounds bounds;
    int light = -1;   // leaves: the index into lights_
    int right = -1;   // inner nodes: the second child (the first follows the node)
    int parent = -1;  // -1 at the root
  };
  struct Item {
    LightBounds bounds;
    int light;
  };

  // Builds the subtree of items [begin, end) and returns its node's index.
  int build(std::vector<Item>& items, size_t begin, size_t end, int parent);
  // The probability of the descent reaching `node` (the tree's share included).
  float reach_pmf(int node, const Point3& p, const Normal3& n) const;
  // The probability of choosing the first child of inner node `node`; nothing when neither
  // child can light the point.
  std::optional<float> first_child_probability(const Node& node, const Point3& p,
                                               const Normal3& n) const;
  float tree_share() const;  // of a sample, against the lights at infinity

  std::vector<const Light*> lights_;    // in the tree
  std::vector<const Light*> infinite_;  // apart from it
  std::vector<Node> nodes_;             // the root first
  std::unordered_map<const Light*, int> leaf_of_;
  std::unordered_map<const Light*, int> infinite_index_;
  std::unique_ptr<AliasLightSampler> by_power_;
};

}  // namespace entropic
