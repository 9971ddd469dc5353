// A SceneComplexity as JSON (numbers at full precision, NaN as null).
#pragma once

#include <optional>
#include <string>

#include "complexity/field_maps.h"
#include "complexity/point_complexity.h"
#include "complexity/scene_complexity.h"

namespace entropic {

struct PointMeasurement {
  Point3 x;
  PointComplexity measures;
};

struct SliceMeasurement {
  Slice slice;
  uint64_t rays = 0;  // per point
  std::vector<FieldRange> ranges;
  std::vector<std::string> files;
};

std::string complexity_json(const SceneComplexity& s,
                            const std::optional<PointMeasurement>& point = std::nullopt,
                            const std::optional<SliceMeasurement>& slice = std::nullopt);

}  // namespace entropic
