// The field maps' files: one EXR with a channel per field, and per field a PNG heat map with a
// colour bar and contour lines.
#pragma once

#include <string>
#include <vector>

#include "complexity/field_grid.h"

namespace entropic {

struct FieldRange {
  std::string name;   // the EXR channel and the PNG's middle name
  float min = 0, max = 0;  // over the grid's points (those with a value)
};

// The names and files write_field_maps() produces for `prefix`.
std::vector<std::string> field_names();
std::vector<std::string> field_map_files(const std::string& prefix);

// Writes prefix.exr and prefix.NAME.png (each under a temporary name, then renamed), every map
// pixel `scale` x `scale` pixels, the colour scale from the least value to mean + 3 sigma, and
// returns each field's whole range. Points none of whose
// directions met the scene have no value (NaN in the EXR, grey in the PNGs).
std::vector<FieldRange> write_field_maps(const FieldGrid& grid, const std::string& prefix,
                                         int scale);

}  // namespace entropic
