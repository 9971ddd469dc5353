// The default camera of an MGF scene, which carries none: inside it when it is closed (a room
// seen from outside shows only the back of its walls), else the whole scene from outside.
#pragma once

#include <optional>

#include "mgf/mgf_reader.h"
#include "parser/scene_importer.h"

namespace entropic {

// The centre of the largest region that the geometry encloses, looking along the longer
// horizontal axis of the bounding box (MGF's up is +Z) towards its farther side.
// The geometry is rasterised into a grid of at most 48 cells along that axis and the empty
// cells that a flood fill from outside the box does not reach are enclosed; of the largest
// connected set of them the eye takes the cell farthest from any surface. Nullopt when
// nothing is enclosed (gaps wider than a cell let the fill in).
std::optional<ImportOptions::LookAt> enclosed_mgf_view(const MgfScene& scene);

// A view of the whole bounding box from the front right, above (MGF's +Z is up): the bounding
// sphere fits the image's shorter side at a field of view of `fov` degrees.
ImportOptions::LookAt outside_mgf_view(const Bounds3& bounds, float fov = 45);

// enclosed_mgf_view, else outside_mgf_view.
ImportOptions::LookAt default_mgf_view(const MgfScene& scene, float fov = 45);

}  // namespace entropic
