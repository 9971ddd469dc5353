// MGF's `sides`: a one-sided surface is invisible from behind (to camera and shadow rays), a
// two-sided one is not; both as imported and after `entropic convert`.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/math.h"
#include "render_helpers.h"

namespace entropic {
namespace {

namespace fs = std::filesystem;

// A grey two-sided emitter (ed 10) at y = 5 behind a wall at y = 3 that faces it (its winding
// normal is +y), both 2 m wide around x = 0, z = 0; the camera at the origin looks down +y at
// the back of the wall. The automatic exposure shows the mean radiance Phi / (pi A (1 - rho))
// as 0.18: with Phi = 2 * 4 ed / K, A = 8 and rho = 0.25 that is ed / (0.75 pi K), so the
// emitter's L = ed / (pi K) shows as 0.18 * 0.75.
std::string scene(int wall_sides) {
  return "m glow =\n\ted 10\n"
         "v a =\n\tp -1 5 -1\nv b =\n\tp 1 5 -1\nv c =\n\tp 1 5 1\nv d =\n\tp -1 5 1\n"
         "f a b c d\n"
         "m wall =\n\tsides " + std::to_string(wall_sides) + "\n\trd 0.5\n"
         "v e =\n\tp -1 3 -1\nv f =\n\tp -1 3 1\nv g =\n\tp 1 3 1\nv h =\n\tp 1 3 -1\n"
         "f e f g h\n";
}

class MgfSides : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("entropic-mgf-sides-" +
                             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    options_.look_at = ImportOptions::LookAt{Point3(0, 0, 0), Point3(0, 5, 0), Vec3(0, 0, 1)};
    options_.fov = 20;
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The centre pixel of a 5x5, 4 spp render of scene(wall_sides).
  float centre(int wall_sides) {
    std::string path = (dir_ / ("wall" + std::to_string(wall_sides) + ".mgf")).string();
    std::ofstream(path) << scene(wall_sides);
    return test::render_file(path, 5, 5, 4, options_).at(2, 2, 1);
  }
  fs::path dir_;
  ImportOptions options_;
};

// Through the back of the one-sided wall the camera sees the emitter; the two-sided wall's
// unlit back is black.
TEST_F(MgfSides, OneSidedWallIsInvisibleFromBehind) {
  EXPECT_NEAR(centre(1), 0.18 * 0.75, 1e-5);
  EXPECT_EQ(centre(2), 0.0f);
}

// The converted scene keeps the wall one-sided ("bool onesided" on its plymesh).
TEST_F(MgfSides, ConvertKeepsTheWallOneSided) {
  std::string mgf = (dir_ / "wall.mgf").string(), pbrt = (dir_ / "wall.pbrt").string();
  std::ofstream(mgf) << scene(1);
  test::convert_scene(mgf, pbrt, options_);
  EXPECT_TRUE(test::images_identical(test::render_file(mgf, 5, 5, 4, options_),
                                     test::render_file(pbrt, 5, 5, 4)));
}

// A closed 4 x 3 x 2.5 m room, every wall facing in, lit by a one-sided ceiling panel.
std::string closed_room() {
  std::string s = "m wall =\n\trd 0.5\n";
  for (int i = 0; i < 8; ++i)
    s += fmt::format("v r{} =\n\tp {} {} {}\n", i, i & 1 ? 4 : 0, i & 2 ? 3 : 0, i & 4 ? 2.5 : 0);
  for (const char* f : {"r0 r1 r3 r2", "r0 r4 r5 r1", "r0 r2 r6 r4", "r1 r5 r7 r3",
                        "r2 r3 r7 r6", "r4 r6 r7 r5"})
    s += fmt::format("f {}\n", f);
  return s + "m lamp =\n\tsides 1\n\ted 1000\n"
             "v l1 =\n\tp 1.5 1 2.4\nv l2 =\n\tp 1.5 2 2.4\nv l3 =\n\tp 2.5 2 2.4\n"
             "v l4 =\n\tp 2.5 1 2.4\nf l1 l2 l3 l4\n";
}

// The default camera of a closed room is inside it, so the image is not black.
TEST_F(MgfSides, TheDefaultCameraOfAClosedRoomIsInside) {
  std::string path = (dir_ / "room.mgf").string();
  std::ofstream(path) << closed_room();
  Image image = test::render_file(path, 8, 8, 4);
  EXPECT_GT(image.at(4, 4, 1), 0.02f);
}

// From outside, the room's near wall hides it; with every surface one-sided (--onesided,
// RenderPark's default) the camera sees through the wall's back onto the lit far wall.
TEST_F(MgfSides, OneSidedRoomsAreSeenIntoFromOutside) {
  std::string path = (dir_ / "room.mgf").string();
  std::ofstream(path) << closed_room();
  ImportOptions outside;
  outside.look_at = ImportOptions::LookAt{Point3(-3, 1.5f, 1.25f), Point3(2, 1.5f, 1.25f), Vec3(0, 0, 1)};
  outside.fov = 20;
  EXPECT_EQ(test::render_file(path, 5, 5, 4, outside).at(2, 2, 1), 0.0f);
  outside.onesided = true;
  EXPECT_GT(test::render_file(path, 5, 5, 4, outside).at(2, 2, 1), 0.02f);
}

}  // namespace
}  // namespace entropic
