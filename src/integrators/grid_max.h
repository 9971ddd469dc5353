// The largest of a small grid of values (a tile's pixel priorities) under updates of a few
// values at a time: each row's largest is kept and a row is scanned again only when one of
// its values changed, so a query after updating a 3x3 block reads three rows and the row
// maxima instead of the whole grid (a tournament tree's branchy log-time updates cost more
// at 16x16). Among equal values the first in row-major order wins, as std::max_element's.
#pragma once

#include <cstddef>
#include <vector>

namespace entropic {

using std::size_t;

class GridMax {
 public:
  // A width x height grid, every value -1.
  void reset(int width, int height);

  void set(int x, int y, float value) {
    values_[size_t(y * width_ + x)] = value;
    dirty_[size_t(y)] = 1;
  }
  // The position (row-major index) of the largest value, and that value.
  struct Best {
    float value;
    int index;
  };
  Best best();

 private:
  int width_ = 0, height_ = 0;
  std::vector<float> values_;
  std::vector<Best> row_best_;
  std::vector<char> dirty_;  // per row: row_best_ is stale
};

}  // namespace entropic
