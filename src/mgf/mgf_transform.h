// MGF transform specifications (the arguments of `xf`, and the tail of `i` and `ies`):
// -t dx dy dz, -rx/-ry/-rz degrees, -s factor, -mx/-my/-mz, and repeat (-i N) and array
// (-a N) groups.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/transform.h"

namespace entropic {

struct MgfTransformGroup {
  Transform transform;  // its options composed left to right (the first acts first)
  int count = 1;        // -i N, or the size of an -a N array
  bool array = false;
};

struct MgfTransformSpec {
  std::vector<MgfTransformGroup> groups;
  bool has_arrays() const;
  // The product of the array sizes (1 without arrays), as a double: it can pass 2^64.
  double instance_count() const;
};

// The instances of a spec's arrays in order (the last array varies fastest), each transform
// built from the previous one: a whole array costs one product per instance, not one per
// index of each instance. A spec without arrays has one instance.
class MgfInstances {
 public:
  explicit MgfInstances(const MgfTransformSpec& spec);
  bool done() const { return done_; }
  const Transform& transform() const { return current_; }
  void next();

 private:
  void compose();

  const MgfTransformSpec& spec_;
  std::vector<int> index_;        // per group: the array index (0 for -i groups)
  std::vector<Transform> power_;  // per group: its transform to the power index_
  Transform current_;
  bool done_ = false;
};

// Parses `words`; a bad option or argument is a SceneError at `loc`.
MgfTransformSpec parse_mgf_transform(std::span<const std::string> words, const FileLoc& loc);

}  // namespace entropic
