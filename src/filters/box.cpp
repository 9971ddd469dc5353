// "box": constant 1 over [-xradius, xradius] x [-yradius, yradius]; sampled uniformly.
#include "filters/filter.h"
#include "filters/filter_params.h"

namespace entropic {

namespace {

class BoxFilter final : public Filter {
 public:
  explicit BoxFilter(Vec2 radius) : radius_(radius) {}
  Vec2 radius() const override { return radius_; }
  float evaluate(Point2 p) const override {
    return std::abs(p.x) <= radius_.x && std::abs(p.y) <= radius_.y ? 1.0f : 0.0f;
  }
  float integral() const override { return 4 * radius_.x * radius_.y; }
  FilterSample sample(Point2 u) const override {
    return {{lerp(u.x, -radius_.x, radius_.x), lerp(u.y, -radius_.y, radius_.y)}, 1};
  }

 private:
  Vec2 radius_;
};

const Registrar kRegistrar(filter_registry(),
                           PluginInfo{
                               "",
                               "box",
                               "Box filter: every sample in the support weighs the same",
                               {{"xradius", "float", "0.5", "half-width along x, in pixels"},
                                {"yradius", "float", "0.5", "half-width along y, in pixels"}}},
                           [](const ParamDict& params,
                              const FilterContext&) -> std::shared_ptr<const Filter> {
                             return std::make_shared<BoxFilter>(read_radius(params, 0.5f));
                           });

}  // namespace

}  // namespace entropic
