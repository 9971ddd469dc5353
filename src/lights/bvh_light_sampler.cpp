#include "lights/bvh_light_sampler.h"

#include <algorithm>
#include <array>

namespace entropic {
namespace {

constexpr int kBuckets = 12;

// The orientation measure of a cone of emission (Conty Estevez and Kulla 2018, eq. 1): the
// solid angle the emission covers, each direction weighted by the cosine falloff beyond the
// normals' cone.
float orientation_measure(const LightBounds& b) {
  float theta_o = safe_acos(b.normals.cos_theta);
  float theta_w = std::min(theta_o + safe_acos(b.cos_theta_e), kPi);
  float sin_o = std::sin(theta_o);
  return 2 * kPi * (1 - b.normals.cos_theta) +
         kPi / 2 *
             (2 * theta_w * sin_o - std::cos(theta_o - 2 * theta_w) - 2 * theta_o * sin_o +
              b.normals.cos_theta);
}

float surface_area(const Bounds3& b) {
  Vec3 d = b.diagonal();
  return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
}

// The cost of a node of these bounds: its power, spread in space and over directions
// (their surface area orientation heuristic).
float split_cost(const LightBounds& b) {
  return b.phi * orientation_measure(b) * surface_area(b.box);
}

// Normals only count with their length; a point in a medium has none.
Normal3 shading_normal(const LightSampleContext& ctx) {
  return ctx.ns != Normal3(0, 0, 0) ? ctx.ns : ctx.n;
}

}  // namespace

BvhLightSampler::BvhLightSampler(const std::vector<std::shared_ptr<Light>>& lights)
    : by_power_(make_power_light_sampler(lights)) {
  std::vector<Item> items;
  for (const auto& light : lights) {
    std::optional<LightBounds> b = light->bounds();
    if (!b) {
      infinite_index_[light.get()] = int(infinite_.size());
      infinite_.push_back(light.get());
    } else if (b->phi > 0) {  // lights that emit nothing are never chosen
      items.push_back({*b, int(lights_.size())});
      lights_.push_back(light.get());
    }
  }
  if (!items.empty()) build(items, 0, items.size(), -1);
}

int BvhLightSampler::build(std::vector<Item>& items, size_t begin, size_t end, int parent) {
  int index = int(nodes_.size());
  nodes_.push_back({});
  nodes_[index].parent = parent;
  if (end - begin == 1) {
    nodes_[index].bounds = items[begin].bounds;
    nodes_[index].light = items[begin].light;
    leaf_of_[lights_[items[begin].light]] = index;
    return index;
  }

  LightBounds all;
  Bounds3 centroids;
  for (size_t i = begin; i < end; ++i) {
    all = bounds_union(all, items[i].bounds);
    centroids.expand(items[i].bounds.box.center());
  }
  // The cheapest split into buckets of centroids along one axis; elongated axes are
  // favoured (pbrt-v4's regularisation by the extent ratio).
  Vec3 extent = all.box.diagonal();
  float max_extent = std::max({extent.x, extent.y, extent.z});
  float best_cost = kInfinity;
  int best_axis = -1, best_bucket = 0;
  auto bucket_of = [&](const Item& item, int axis) {
    float lo = centroids.min[axis], hi = centroids.max[axis];
    int b = int(kBuckets * (item.bounds.box.center()[axis] - lo) / (hi - lo));
    return std::clamp(b, 0, kBuckets - 1);
  };
  for (int axis = 0; axis < 3; ++axis) {
    if (!(centroids.max[axis] > centroids.min[axis])) continue;
    std::array<LightBounds, kBuckets> buckets{};
    for (size_t i = begin; i < end; ++i) {
      LightBounds& b = buckets[bucket_of(items[i], axis)];
      b = bounds_union(b, items[i].bounds);
    }
    float regularise = extent[axis] > 0 ? max_extent / extent[axis] : 1;
    for (int split = 0; split < kBuckets - 1; ++split) {
      LightBounds below, above;
      for (int b = 0; b <= split; ++b) below = bounds_union(below, buckets[b]);
      for (int b = split + 1; b < kBuckets; ++b) above = bounds_union(above, buckets[b]);
      if (below.phi == 0 || above.phi == 0) continue;
      float cost = regularise * (split_cost(below) + split_cost(above));
      if (cost < best_cost) {
        best_cost = cost;
        best_axis = axis;
        best_bucket = split;
      }
    }
  }

  size_t mid = begin;
  if (best_axis >= 0)
    mid = size_t(std::partition(items.begin() + std::ptrdiff_t(begin),
                                items.begin() + std::ptrdiff_t(end),
                                [&](const Item& item) {
                                  return bucket_of(item, best_axis) <= best_bucket;
                                }) -
                 items.begin());
  // Coincident centroids (or a split with an empty side): halves by count.
  if (mid == begin || mid == end) mid = begin + (end - begin) / 2;

  build(items, begin, mid, index);
  int right = build(items, mid, end, index);
  nodes_[index].right = right;
  nodes_[index].bounds = all;
  return index;
}

float BvhLightSampler::tree_share() const {
  if (nodes_.empty()) return 0;
  return 1 / float(infinite_.size() + 1);
}

std::optional<float> BvhLightSampler::first_child_probability(const Node& node, const Point3& p,
                                                              const Normal3& n) const {
  double i0 = nodes_[&node - nodes_.data() + 1].bounds.importance(p, n);
  double i1 = nodes_[node.right].bounds.importance(p, n);
  if (!(i0 > 0) && !(i1 > 0)) return std::nullopt;
  return float(i0 / (i0 + i1));
}

std::optional<SampledLight> BvhLightSampler::sample(const LightSampleContext& ctx,
                                                    float u) const {
  float tree = tree_share();
  if (u >= tree) {  // a light at infinity, uniformly
    if (infinite_.empty()) return std::nullopt;
    float p_inf = 1 - tree;
    size_t i = std::min(size_t((u - tree) / p_inf * infinite_.size()), infinite_.size() - 1);
    return SampledLight{infinite_[i], p_inf / infinite_.size()};
  }
  u = std::min(u / tree, kOneMinusEpsilon);
  Normal3 n = shading_normal(ctx);
  float pmf = tree;
  int index = 0;
  for (;;) {
    const Node& node = nodes_[index];
    if (node.light >= 0) {
      // Below the root, a child with no importance is never reached.
      if (index == 0 && !(node.bounds.importance(ctx.p, n) > 0)) return std::nullopt;
      return SampledLight{lights_[node.light], pmf};
    }
    std::optional<float> p0 = first_child_probability(node, ctx.p, n);
    if (!p0) return std::nullopt;
    if (u < *p0) {
      index = index + 1;
      u = std::min(u / *p0, kOneMinusEpsilon);
      pmf *= *p0;
    } else {
      index = node.right;
      u = std::min((u - *p0) / (1 - *p0), kOneMinusEpsilon);
      pmf *= 1 - *p0;
    }
  }
}

float BvhLightSampler::reach_pmf(int index, const Point3& p, const Normal3& n) const {
  const Node& node = nodes_[index];
  if (node.parent < 0) {
    if (node.light >= 0 && !(node.bounds.importance(p, n) > 0)) return 0;
    return tree_share();
  }
  // Multiplied from the root down, in the order sample() multiplies.
  float above = reach_pmf(node.parent, p, n);
  if (above == 0) return 0;
  std::optional<float> p0 = first_child_probability(nodes_[node.parent], p, n);
  if (!p0) return 0;
  return above * (index == node.parent + 1 ? *p0 : 1 - *p0);
}

float BvhLightSampler::pmf(const LightSampleContext& ctx, const Light* light) const {
  if (auto it = infinite_index_.find(light); it != infinite_index_.end())
    return (1 - tree_share()) / infinite_.size();
  auto it = leaf_of_.find(light);
  if (it == leaf_of_.end()) return 0;
  return reach_pmf(it->second, ctx.p, shading_normal(ctx));
}

}  // namespace entropic
