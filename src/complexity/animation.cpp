#include "complexity/animation.h"

#include <algorithm>
#include <cmath>

namespace entropic {

namespace {

std::vector<JointEntry> sorted(std::span<const JointEntry> m) {
  std::vector<JointEntry> s(m.begin(), m.end());
  std::sort(s.begin(), s.end(), [](const JointEntry& a, const JointEntry& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  return s;
}

}  // namespace

double matrix_distance(std::span<const JointEntry> x, std::span<const JointEntry> y) {
  std::vector<JointEntry> a = sorted(x), b = sorted(y);
  auto before = [](const JointEntry& p, const JointEntry& q) {
    return p.i != q.i ? p.i < q.i : p.j < q.j;
  };
  double sum = 0;
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    double d;
    if (j == b.size() || (i < a.size() && before(a[i], b[j]))) {
      d = a[i++].p;
    } else if (i == a.size() || before(b[j], a[i])) {
      d = b[j++].p;
    } else {
      d = a[i++].p - b[j++].p;
    }
    sum += d * d;
  }
  return std::sqrt(sum);
}

FramePair compare_frames(std::span<const JointEntry> joint_k, std::span<const JointEntry> joint_l,
                         int cell_count) {
  FramePair f;
  f.complexity = matrix_distance(pair_information(joint_k, cell_count),
                                 pair_information(joint_l, cell_count));
  f.euclidean = matrix_distance(joint_k, joint_l);
  return f;
}

}  // namespace entropic
