#include "integrators/grid_max.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/rng.h"

namespace entropic {
namespace {

// After every update the grid's best is std::max_element's over the values in row-major
// order: the largest, the first among equals (values from a few levels, so ties are common).
TEST(GridMax, AgreesWithMaxElementUnderUpdates) {
  for (auto [w, h] : {std::pair{16, 16}, std::pair{5, 3}, std::pair{1, 7}}) {
    GridMax grid;
    grid.reset(w, h);
    std::vector<float> values(size_t(w * h), -1);
    PCG32 rng(uint64_t(w * 31 + h), 1);
    for (int step = 0; step < 2000; ++step) {
      const int x = int(rng.uniform() * w), y = int(rng.uniform() * h);
      const float v = float(int(rng.uniform() * 6)) - 1;  // -1 (closed), 0, ..., 4
      grid.set(x, y, v);
      values[size_t(y * w + x)] = v;
      const auto expected = std::max_element(values.begin(), values.end());
      const GridMax::Best best = grid.best();
      ASSERT_EQ(best.value, *expected) << step;
      ASSERT_EQ(best.index, int(expected - values.begin())) << step;
    }
  }
}

TEST(GridMax, ResetClosesEveryValue) {
  GridMax grid;
  grid.reset(4, 4);
  grid.set(3, 2, 7);
  EXPECT_EQ(grid.best().value, 7);
  EXPECT_EQ(grid.best().index, 11);
  grid.reset(4, 4);
  EXPECT_EQ(grid.best().value, -1);
  EXPECT_EQ(grid.best().index, 0);
}

}  // namespace
}  // namespace entropic
