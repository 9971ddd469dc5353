#include "complexity/complexity_json.h"

#include <nlohmann/json.hpp>

namespace entropic {

std::string complexity_json(const SceneComplexity& s, const std::optional<PointMeasurement>& point) {
  nlohmann::ordered_json j;
  j["HP"] = s.channel.HP;
  j["HS"] = s.channel.HS;
  j["HJ"] = s.channel.HJ;
  j["IS"] = s.channel.IS;
  j["IcS"] = s.ic_s;
  j["discretisation_error"] = s.discretisation_error;
  j["relative_accuracy"] = s.relative_accuracy;  // NaN is written as null
  j["IS_sampling_bias"] = s.is_sampling_bias;
  j["cells"] = s.cells;
  j["area"] = s.area;
  j["lines"] = s.lines;
  j["lines_hit"] = s.lines_hit;
  j["segments"] = s.segments;
  j["grazing_segments"] = s.grazing;
  j["escaped_share"] = s.escaped_share;
  if (point) {
    const PointComplexity& p = point->measures;
    j["point"] = {{"x", {point->x.x, point->x.y, point->x.z}},
                  {"Hp", p.entropy},
                  {"Ip", p.information},
                  {"Hc", p.cross_entropy},
                  {"Icp", p.continuous},
                  {"Icp_distance", p.distance},
                  {"Icp_orientation", p.orientation},
                  {"rays", p.rays},
                  {"lost", p.lost}};
  }
  return j.dump(2) + "\n";
}

}  // namespace entropic
