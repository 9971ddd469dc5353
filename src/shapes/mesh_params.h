// Parameter reading shared by the mesh shape plugins (trianglemesh, bilinearmesh, loopsubdiv):
// vertex arrays and index lists from the scene file, with errors at the offending parameter.
#pragma once

#include <string>
#include <vector>

#include "core/param_dict.h"

namespace entropic {

// "P" as a non-empty array; an error at the directive if missing.
std::vector<Point3> required_positions(const ParamDict& params, const std::string& shape);

// Errors unless `indices` has a multiple of `per_primitive` entries, each in [0, vertices).
void check_indices(const ParamDict& params, const std::string& name, const std::vector<int>& indices,
                   int per_primitive, size_t vertices);

// "indices" checked as above; if absent, a lone primitive of exactly `per_primitive` vertices
// gets the identity list (pbrt-v4 allows that), anything else is an error at the directive.
std::vector<int> read_indices(const ParamDict& params, const std::string& shape,
                              int per_primitive, size_t vertices);

// Errors unless an optional per-vertex array (N, uv, S) is empty or has `vertices` entries.
void check_per_vertex(const ParamDict& params, const std::string& name, size_t count,
                      size_t vertices);

// A mesh with the arrays every inline indexed mesh (trianglemesh, bilinearmesh) takes, checked
// as above: "P", "indices" and the optional per-vertex "N" and "uv". `Mesh` has the vectors
// positions, indices, normals and uvs.
template <typename Mesh>
Mesh read_inline_mesh(const ParamDict& params, const std::string& shape, int per_primitive) {
  Mesh mesh;
  mesh.positions = required_positions(params, shape);
  size_t nv = mesh.positions.size();
  mesh.indices = read_indices(params, shape, per_primitive, nv);
  mesh.normals = params.get_normals("N");
  check_per_vertex(params, "N", mesh.normals.size(), nv);
  mesh.uvs = params.get_point2s("uv");
  check_per_vertex(params, "uv", mesh.uvs.size(), nv);
  return mesh;
}

}  // namespace entropic
