// "triangle": the separable tent max(0, rx - |x|) max(0, ry - |y|); sampled exactly by
// inverting the tent's cdf on each axis.
#include "filters/filter.h"
#include "filters/filter_params.h"

namespace entropic {

namespace {

// Inverts the cdf of the tent density (r - |x|) / r^2 on [-r, r].
float sample_tent(float u, float r) {
  return u < 0.5f ? r * (std::sqrt(2 * u) - 1) : r * (1 - std::sqrt(2 * (1 - u)));
}

class TriangleFilter final : public Filter {
 public:
  explicit TriangleFilter(Vec2 radius) : radius_(radius) {}
  Vec2 radius() const override { return radius_; }
  float evaluate(Point2 p) const override {
    return std::max(0.0f, radius_.x - std::abs(p.x)) * std::max(0.0f, radius_.y - std::abs(p.y));
  }
  float integral() const override { return sqr(radius_.x) * sqr(radius_.y); }
  FilterSample sample(Point2 u) const override {
    return {{sample_tent(u.x, radius_.x), sample_tent(u.y, radius_.y)}, 1};
  }

 private:
  Vec2 radius_;
};

const Registrar kRegistrar(filter_registry(),
                           PluginInfo{"",
                                      "triangle",
                                      "Triangle (tent) filter",
                                      {{"xradius", "float", "2", "half-width along x, in pixels"},
                                       {"yradius", "float", "2", "half-width along y, in pixels"}}},
                           [](const ParamDict& params,
                              const FilterContext&) -> std::shared_ptr<const Filter> {
                             return std::make_shared<TriangleFilter>(read_radius(params, 2.0f));
                           });

}  // namespace

}  // namespace entropic
