// The Embree device both Embree scenes of this folder (embree_scene.cpp, polygon_crossings.cpp)
// start from; included only by their sources, which alone see <embree3/rtcore.h>.
#pragma once

#include <embree3/rtcore.h>

namespace entropic {

// A new Embree device with the default configuration; a std::runtime_error naming Embree's
// error code when there is none.
RTCDevice new_embree_device();

}  // namespace entropic
