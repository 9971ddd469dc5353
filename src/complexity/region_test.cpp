// Region complexity and the cluster index on the closed cube, against the analytic form factors.
#include "complexity/region.h"

#include <gtest/gtest.h>

#include <cmath>

#include "complexity/scene_complexity.h"
#include "complexity/test_scenes.h"

namespace entropic {
namespace {

using test::kCubeAdjacent;
using test::kCubeOpposite;

class CubeRegions : public ::testing::Test {
 protected:
  CubeRegions()
      : scene_(test::closed_box(RGB(0.5f), -1, RGB(0))),
        cells_(uniform_cells(scene_.patches(), 0)),
        counts_(cast_global_lines(scene_, cells_, {1'000'000, 11})),
        shares_(channel_shares(cells_, counts_)),
        whole_(scene_complexity(cells_, counts_)) {}

  // The inner sides of the given faces (face k's is patch 2k).
  RegionComplexity faces(std::initializer_list<int> list) const {
    std::vector<bool> in(cells_.size(), false);
    for (int f : list) in[2 * f] = true;
    return region_complexity(counts_, in, shares_.a, shares_.total_area);
  }

  PatchScene scene_;
  ElementTree cells_;
  GlobalLineCounts counts_;
  CellShares shares_;
  SceneComplexity whole_;
};

TEST_F(CubeRegions, TheWholeSceneIsOneCluster) {
  RegionComplexity r = faces({0, 1, 2, 3, 4, 5});
  EXPECT_EQ(r.cells, 6);
  EXPECT_NEAR(r.area_share, 1, 1e-12);
  EXPECT_NEAR(r.is, whole_.channel.IS, 1e-12);
  EXPECT_NEAR(r.is_internal, whole_.channel.IS, 1e-12);
  EXPECT_NEAR(r.ic, whole_.ic_s, 1e-9);
  EXPECT_NEAR(r.ic_internal, whole_.ic_s, 1e-9);
  EXPECT_TRUE(std::isinf(r.cluster_index));
}

TEST_F(CubeRegions, RegionsOfAPartitionAddUp) {
  RegionComplexity a = faces({0, 3}), b = faces({1, 2, 4, 5});
  EXPECT_NEAR(a.is + b.is, whole_.channel.IS, 1e-12);
  EXPECT_NEAR(a.ic + b.ic, whole_.ic_s, 1e-9);
  EXPECT_NEAR(a.area_share + b.area_share, 1, 1e-12);
}

TEST_F(CubeRegions, ClusterIndexByHand) {
  // One face sees nothing of itself: no internal dependence. Its share of IS is a sixth.
  RegionComplexity floor = faces({0});
  EXPECT_EQ(floor.is_internal, 0);
  EXPECT_EQ(floor.cluster_index, 0);
  EXPECT_NEAR(floor.is, whole_.channel.IS / 6, 2e-3);
  // Floor and ceiling: I_ij = a_i F_ij log2(F_ij / a_j) with a = 1/6, so
  // IS(s, s) = 2 (1/6) F_o log2(6 F_o) and IS(s) = 2 (1/6) (4 F_a log2(6 F_a) + F_o log2(6 F_o)).
  double inside = 2.0 / 6 * kCubeOpposite * std::log2(6 * kCubeOpposite);
  double all = 2.0 / 6 *
               (4 * kCubeAdjacent * std::log2(6 * kCubeAdjacent) +
                kCubeOpposite * std::log2(6 * kCubeOpposite));
  RegionComplexity pair = faces({0, 1});
  EXPECT_NEAR(pair.is_internal, inside, 2e-3);  // 0.0175
  EXPECT_NEAR(pair.is, all, 2e-3);              // 0.0877
  EXPECT_NEAR(pair.cluster_index, inside / (all - inside), 0.03);  // 0.249
  EXPECT_GT(pair.ic_cluster_index, 0);
}

}  // namespace
}  // namespace entropic
