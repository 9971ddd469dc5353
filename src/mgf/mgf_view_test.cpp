#include "mgf/mgf_view.h"

#include <gtest/gtest.h>

namespace entropic {
namespace {

// An axis-aligned box as six MGF faces, `skip` faces left out (0: closed; 1: no top).
std::string box(float x0, float y0, float z0, float x1, float y1, float z1, int skip = 0,
                const std::string& prefix = "b") {
  std::string s;
  for (int i = 0; i < 8; ++i)
    s += fmt::format("v {}{} =\n\tp {} {} {}\n", prefix, i, i & 1 ? x1 : x0, i & 2 ? y1 : y0,
                     i & 4 ? z1 : z0);
  const int faces[6][4] = {{0, 2, 3, 1}, {0, 1, 5, 4}, {0, 4, 6, 2},
                           {1, 3, 7, 5}, {2, 6, 7, 3}, {4, 5, 7, 6}};  // the top is last
  for (int f = 0; f < 6 - skip; ++f)
    s += fmt::format("f {0}{1} {0}{2} {0}{3} {0}{4}\n", prefix, faces[f][0], faces[f][1],
                     faces[f][2], faces[f][3]);
  return s;
}

MgfScene read(const std::string& text) { return read_mgf_string(text, "view.mgf"); }

TEST(MgfView, AClosedRoomIsSeenFromInsideAlongItsLongerSide) {
  // 6 x 4 x 3 m with a closed 1 m crate: the eye is in the room, not in the crate, at least
  // 1.4 m (of the possible 1.5) from floor and ceiling and as far from the side walls.
  MgfScene s = read(box(0, 0, 0, 6, 4, 3) + box(4.5f, 0.5f, 0, 5.5f, 1.5f, 1, 0, "c"));
  auto view = enclosed_mgf_view(s);
  ASSERT_TRUE(view);
  const Point3& e = view->eye;
  EXPECT_GE(std::min({e.x, 6 - e.x, e.y, 4 - e.y, e.z, 3 - e.z}), 1.4f);
  EXPECT_FALSE(e.x > 4.5f && e.x < 5.5f && e.y > 0.5f && e.y < 1.5f && e.z < 1);
  Vec3 d = view->look - e;
  EXPECT_EQ(d.y, 0);
  EXPECT_EQ(d.z, 0);
  EXPECT_EQ(d.x, e.x <= 3 ? 1 : -1);  // towards the farther end wall
  EXPECT_EQ(view->up, Vec3(0, 0, 1));
}

TEST(MgfView, AnOpenSceneIsSeenFromOutside) {
  MgfScene s = read(box(0, 0, 0, 6, 4, 3, 1));  // no ceiling: the fill gets in
  EXPECT_FALSE(enclosed_mgf_view(s));
  ImportOptions::LookAt v = default_mgf_view(s);
  EXPECT_TRUE(v.eye.x > 6 || v.eye.y < 0 || v.eye.z > 3);
  EXPECT_EQ(v.look, s.bounds.center());
  EXPECT_FALSE(enclosed_mgf_view(read("")));
}

}  // namespace
}  // namespace entropic
