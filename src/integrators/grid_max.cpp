#include "integrators/grid_max.h"

namespace entropic {

using std::size_t;

void GridMax::reset(int width, int height) {
  width_ = width;
  height_ = height;
  values_.assign(size_t(width) * size_t(height), -1);
  row_best_.assign(size_t(height), Best{-1, 0});
  dirty_.assign(size_t(height), 1);
}

GridMax::Best GridMax::best() {
  Best best{-1, 0};
  for (int y = 0; y < height_; ++y) {
    Best& row = row_best_[size_t(y)];
    if (dirty_[size_t(y)]) {
      const float* v = values_.data() + size_t(y * width_);
      int at = 0;
      for (int x = 1; x < width_; ++x)
        if (v[x] > v[at]) at = x;
      row = {v[at], y * width_ + at};
      dirty_[size_t(y)] = 0;
    }
    if (y == 0 || row.value > best.value) best = row;
  }
  return best;
}

}  // namespace entropic
