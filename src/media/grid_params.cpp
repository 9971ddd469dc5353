#include "media/grid_params.h"

namespace entropic {

std::vector<ParamSpec> grid_size_params() {
  return {{"nx", "integer", "1", "grid resolution in x"},
          {"ny", "integer", "1", "grid resolution in y"},
          {"nz", "integer", "1", "grid resolution in z"},
          {"p0", "point3", "0 0 0", "box corner in medium space"},
          {"p1", "point3", "1 1 1", "opposite box corner"}};
}

GridSize read_grid_size(const ParamDict& params) {
  GridSize n{params.get_int("nx", 1), params.get_int("ny", 1), params.get_int("nz", 1)};
  const char* names[3] = {"nx", "ny", "nz"};
  int values[3] = {n.nx, n.ny, n.nz};
  for (int a = 0; a < 3; ++a)
    if (values[a] < 1) throw_error(params.find(names[a])->loc, "'{}' must be >= 1", names[a]);
  return n;
}

}  // namespace entropic
