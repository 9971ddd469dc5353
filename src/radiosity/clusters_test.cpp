#include "radiosity/clusters.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radiosity/test_scenes.h"

namespace entropic {
namespace {

// A 7 x 5 floor of unit quads of growing size (so areas differ), facing up.
std::vector<Patch> floor_tiles() {
  std::vector<Patch> tiles;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 5; ++j) {
      float s = 1 + 0.1f * float(i * 5 + j);
      Point3 o(3.0f * i, 3.0f * j, 0);
      tiles.push_back(test::quad(o, o + Vec3(s, 0, 0), o + Vec3(s, s, 0), o + Vec3(0, s, 0)));
    }
  return tiles;
}

TEST(ClusterTree, EveryPatchInExactlyOneSmallestCluster) {
  std::vector<Patch> tiles = floor_tiles();
  ElementTree tree(tiles);
  ClusterTree clusters(tree);
  std::vector<int> seen(tiles.size(), 0);
  for (int c = 0; c < int(clusters.size()); ++c) {
    double area = 0;
    for (NodeRef child : clusters.children(c)) {
      if (child.is_cluster()) {
        EXPECT_EQ(clusters[child.index()].parent, c);
        EXPECT_GT(child.index(), c);  // parents first: push goes down in index order
        area += clusters[child.index()].area;
      } else {
        ++seen[child.index()];
        area += tree[child.index()].area;
      }
    }
    EXPECT_LE(clusters.children(c).size(), size_t(kClusterPatches));
    EXPECT_NEAR(clusters[c].area, area, 1e-9 * area);
  }
  for (int count : seen) EXPECT_EQ(count, 1);
}

// The root cluster's points fall on each patch in proportion to its area, and carry the
// patch's share of the cluster.
TEST(ClusterTree, SamplesAreUniformOverThePatches) {
  std::vector<Patch> tiles = floor_tiles();
  ElementTree tree(tiles);
  ClusterTree clusters(tree);
  PCG32 rng(1, 2);
  const int n = 200000;
  std::vector<int> hits(tiles.size(), 0);
  for (int k = 0; k < n; ++k) {
    float u = rng.uniform();
    SurfacePoint point = clusters.at(0, {u, rng.uniform()});
    int patch = point.element->patch;
    ++hits[patch];
    ASSERT_NEAR(point.share, tiles[patch].area / clusters[0].area, 1e-6);
  }
  for (size_t p = 0; p < tiles.size(); ++p) {
    double share = tiles[p].area / clusters[0].area;
    // Four binomial standard deviations.
    EXPECT_NEAR(hits[p] / double(n), share, 4 * std::sqrt(share * (1 - share) / n)) << p;
  }
}

// Power a cluster receives reaches its patches as one irradiance, with its ancestors', and
// pulling up gives the area-weighted mean radiosity.
TEST(ClusterTree, PushSpreadsIrradianceAndPullAverages) {
  std::vector<Patch> tiles = floor_tiles();
  ElementTree tree(tiles);
  ClusterTree clusters(tree);
  // The smallest cluster holding each patch.
  std::vector<int> holder(tiles.size(), -1);
  for (int c = 0; c < int(clusters.size()); ++c)
    for (NodeRef child : clusters.children(c))
      if (!child.is_cluster()) holder[child.index()] = c;
  int inner = clusters.children(0)[0].index();
  auto under = [&](int patch) {
    for (int c = holder[patch]; c >= 0; c = clusters[c].parent)
      if (c == inner) return true;
    return false;
  };
  clusters[0].received = RGB(float(clusters[0].area));          // irradiance 1 everywhere
  clusters[inner].received = RGB(2 * float(clusters[inner].area));  // 2 more below `inner`
  clusters.push(tree);
  for (int p = 0; p < int(tiles.size()); ++p)
    EXPECT_NEAR(tree[p].received.r / tree[p].area, under(p) ? 3 : 1, 1e-5) << p;
  EXPECT_EQ(clusters[0].received, RGB(0));
  EXPECT_EQ(clusters[inner].received, RGB(0));

  for (int p = 0; p < int(tiles.size()); ++p) tree[p].radiosity = RGB(float(p));
  clusters.pull(tree);
  double power = 0;
  for (int p = 0; p < int(tiles.size()); ++p) power += p * tiles[p].area;
  EXPECT_NEAR(clusters[0].radiosity.r, power / clusters[0].area, 1e-5 * power);
}

}  // namespace
}  // namespace entropic
