// A SceneComplexity as JSON (numbers at full precision, NaN as null).
#pragma once

#include <optional>
#include <string>

#include "complexity/point_complexity.h"
#include "complexity/scene_complexity.h"

namespace entropic {

struct PointMeasurement {
  Point3 x;
  PointComplexity measures;
};

std::string complexity_json(const SceneComplexity& s,
                            const std::optional<PointMeasurement>& point = std::nullopt);

}  // namespace entropic
