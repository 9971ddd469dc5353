// A SceneComplexity as JSON (numbers at full precision, NaN as null).
#pragma once

#include <string>

#include "complexity/scene_complexity.h"

namespace entropic {

std::string complexity_json(const SceneComplexity& s);

}  // namespace entropic
