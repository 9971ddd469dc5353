// A reader for PLY polygon files (ASCII, binary little- and big-endian), for "plymesh".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/math.h"

namespace entropic {

struct PlyMesh {
  std::vector<Point3> positions;  // vertex x y z
  std::vector<Normal3> normals;   // nx ny nz, if the file has all three
  std::vector<Point2> uvs;        // u v, s t, texture_u texture_v or texture_s texture_t
  std::vector<int> indices;       // 3 per triangle; polygons are split into triangle fans
};

// Problems with a PLY file; what() is "<path>: <problem>".
class PlyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the vertex and face elements and skips every other element and property.
PlyMesh read_ply(const std::string& path);
// The same for a file's contents; `path` names it in errors.
PlyMesh parse_ply(const std::string& data, const std::string& path);

}  // namespace entropic
