// Field maps: the slice syntax, the grid's points, Prop. 2 of §3.1.1 and thread counts.
#include "complexity/field_grid.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "complexity/scene_complexity.h"
#include "complexity/test_scenes.h"

namespace entropic {
namespace {

TEST(FieldGrid, ParsesSlices) {
  Slice s = parse_slice("y=0.25");
  EXPECT_EQ(s.axis, 1);
  EXPECT_EQ(s.value, 0.25f);
  EXPECT_THROW(parse_slice("w=1"), std::invalid_argument);
  EXPECT_THROW(parse_slice("z"), std::invalid_argument);
  EXPECT_THROW(parse_slice("z=1x"), std::invalid_argument);
  EXPECT_THROW(parse_slice("z=nan"), std::invalid_argument);
}

FieldGrid cube_grid(Slice slice) {
  PatchScene scene(test::closed_box(RGB(0.5f), -1, RGB(0)));
  ElementTree cells = uniform_cells(scene.patches(), 1);
  GlobalLineCounts counts = cast_global_lines(scene, cells, {50'000, 1});
  return field_grid(scene, cells, channel_shares(cells, counts), scene.bounds(), slice, 2000, 3);
}

TEST(FieldGrid, RegularCellsHaveAFlatCrossEntropyField) {
  Slice slice;
  slice.axis = 0;
  slice.value = 0.3f;
  slice.width = 4;
  slice.height = 3;
  FieldGrid g = cube_grid(slice);
  ASSERT_EQ(g.points.size(), 12u);
  // Columns go along y, rows down z, at the cells' centres.
  EXPECT_NEAR(g.points[0].x, 0.3f, 1e-6);
  EXPECT_NEAR(g.points[0].y, 0.125f, 1e-6);
  EXPECT_NEAR(g.points[0].z, 5.0f / 6, 1e-6);
  EXPECT_NEAR(g.points[11].y, 0.875f, 1e-6);
  EXPECT_NEAR(g.points[11].z, 1.0f / 6, 1e-6);
  // Prop. 2: 24 cells of equal area, so H_c = log2 24 wherever x is.
  for (const PointComplexity& p : g.fields) {
    EXPECT_EQ(p.lost, 0u);
    EXPECT_NEAR(p.cross_entropy, std::log2(24.0), 1e-9);
  }
}

TEST(FieldGrid, SameForAnyThreadCount) {
  Slice slice;
  slice.width = slice.height = 5;
  slice.value = 0.5f;
  std::vector<double> values[2];
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
    for (const PointComplexity& p : cube_grid(slice).fields) values[threads - 1].push_back(p.continuous);
  }
  EXPECT_EQ(values[0], values[1]);
}

}  // namespace
}  // namespace entropic
