// The lattice parameters of pbrt-v4's grid media: "nx", "ny", "nz" and value arrays of
// nx * ny * nz entries, x fastest.
#pragma once

#include <optional>
#include <vector>

#include "core/param_dict.h"
#include "media/sampled_grid.h"

namespace entropic {

struct GridSize {
  int nx, ny, nz;
  size_t count() const { return size_t(nx) * ny * nz; }
};

std::vector<ParamSpec> grid_size_params();  // nx, ny, nz
GridSize read_grid_size(const ParamDict& params);

// The grid of parameter `name` from its `values` (empty: absent, then nullopt); a count other
// than nx * ny * nz is an error at the parameter.
template <typename T>
std::optional<SampledGrid<T>> make_grid(const ParamDict& params, const char* name,
                                        std::vector<T> values, const GridSize& n) {
  if (values.empty()) return std::nullopt;
  if (values.size() != n.count())
    throw_error(params.find(name)->loc, "'{}' has {} values; nx * ny * nz = {} x {} x {} = {}",
                name, values.size(), n.nx, n.ny, n.nz, n.count());
  return SampledGrid<T>(std::move(values), n.nx, n.ny, n.nz);
}

}  // namespace entropic
