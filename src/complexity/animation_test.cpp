// Animation complexity between frames (eqs. 3.33-3.36) on joints small enough to do by hand.
#include "complexity/animation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace entropic {
namespace {

TEST(Animation, MatrixDistanceCountsMissingEntriesAsZero) {
  std::vector<JointEntry> x = {{0, 1, 3}}, y = {{2, 2, 2}, {0, 1, 1}};
  EXPECT_DOUBLE_EQ(matrix_distance(x, y), std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(matrix_distance(y, x), std::sqrt(8.0));
  EXPECT_EQ(matrix_distance(x, x), 0);
}

TEST(Animation, TwoCellsByHand) {
  // Frame k: the two cells see only each other, a = (1/2, 1/2), I_01 = I_10 = 1/2 log2 2 = 1/2.
  // Frame l: independent, every p_ij = 1/4, every I_ij = 0.
  std::vector<JointEntry> k = {{0, 1, 0.5}, {1, 0, 0.5}};
  std::vector<JointEntry> l = {{0, 0, 0.25}, {0, 1, 0.25}, {1, 0, 0.25}, {1, 1, 0.25}};
  FramePair f = compare_frames(k, l, 2);
  EXPECT_NEAR(f.complexity, std::sqrt(0.5), 1e-12);  // sqrt(2 (1/2)^2)
  EXPECT_NEAR(f.euclidean, 0.5, 1e-12);              // sqrt(4 (1/4)^2)
  FramePair same = compare_frames(l, l, 2);
  EXPECT_EQ(same.complexity, 0);
  EXPECT_EQ(same.euclidean, 0);
}

}  // namespace
}  // namespace entropic
