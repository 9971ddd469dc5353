#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "shapes/ply_reader.h"
#include "shapes/shape_test_util.h"

namespace entropic {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / name).string();
}

void write_file(const std::string& path, const std::string& data) {
  std::ofstream(path, std::ios::binary) << data;
}

// A unit square (as a quad) with an apex triangle: vertices with position, normal, uv and an
// extra ignored property; faces with an extra ignored property; an extra "edge" element.
const char* kHeader =
    "ply\n"
    "format {} 1.0\n"
    "comment written by the entropic tests\n"
    "element vertex 5\n"
    "property float x\nproperty float y\nproperty float z\n"
    "property float nx\nproperty float ny\nproperty float nz\n"
    "property float {}\nproperty float {}\n"
    "property uchar red\n"
    "element face 2\n"
    "property uchar flags\n"
    "property list uchar {} vertex_indices\n"
    "element edge 1\n"
    "property int vertex1\nproperty int vertex2\n"
    "end_header\n";

const float kVertices[5][8] = {{0, 0, 0, 0, 0, 1, 0, 0},
                               {1, 0, 0, 0, 0, 1, 1, 0},
                               {1, 1, 0, 0, 0, 1, 1, 1},
                               {0, 1, 0, 0, 0, 1, 0, 1},
                               {0.5f, -1, 0, 0, 0, 1, 0.5f, 0.5f}};
const std::vector<std::vector<int>> kFaces = {{0, 1, 2, 3}, {0, 4, 1}};

std::string ascii_ply() {
  std::string s = fmt::format(fmt::runtime(kHeader), "ascii", "u", "v", "int");
  for (const auto& v : kVertices)
    s += fmt::format("{} {} {} {} {} {} {} {} 255\n", v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]);
  for (const auto& f : kFaces) {
    s += fmt::format("7 {}", f.size());
    for (int i : f) s += fmt::format(" {}", i);
    s += "\r\n";  // line ends do not matter in the body
  }
  return s + "0 1\n";
}

template <typename T>
void put(std::string* s, T value, bool big_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  s->append(bytes, sizeof(T));
}

std::string binary_ply(bool big_endian) {
  std::string s = fmt::format(fmt::runtime(kHeader),
                              big_endian ? "binary_big_endian" : "binary_little_endian", "s", "t",
                              "uint");
  for (const auto& v : kVertices) {
    for (float x : v) put(&s, x, big_endian);
    put(&s, uint8_t(255), big_endian);
  }
  for (const auto& f : kFaces) {
    put(&s, uint8_t(7), big_endian);
    put(&s, uint8_t(f.size()), big_endian);
    for (int i : f) put(&s, uint32_t(i), big_endian);
  }
  put(&s, int32_t(0), big_endian);
  put(&s, int32_t(1), big_endian);
  return s;
}

void expect_test_mesh(const PlyMesh& m) {
  ASSERT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.positions[4], Point3(0.5f, -1, 0));
  ASSERT_EQ(m.normals.size(), 5u);
  EXPECT_EQ(m.normals[2], Normal3(0, 0, 1));
  ASSERT_EQ(m.uvs.size(), 5u);
  EXPECT_EQ(m.uvs[2], Point2(1, 1));
  EXPECT_EQ(m.uvs[4], Point2(0.5f, 0.5f));
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3, 0, 4, 1}));  // the quad is split
}

TEST(PlyReader, ReadsAsciiAndBothBinaryByteOrders) {
  std::string a = temp_path("ascii.ply"), le = temp_path("le.ply"), be = temp_path("be.ply");
  write_file(a, ascii_ply());
  write_file(le, binary_ply(false));
  write_file(be, binary_ply(true));
  expect_test_mesh(read_ply(a));
  expect_test_mesh(read_ply(le));
  expect_test_mesh(read_ply(be));
}

std::string ply_error_for_path(const std::string& path) {
  try {
    read_ply(path);
  } catch (const PlyError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "no error";
}

std::string ply_error(const std::string& name, const std::string& contents) {
  std::string path = temp_path(name);
  write_file(path, contents);
  return ply_error_for_path(path);
}

TEST(PlyReader, ErrorsNameTheFileAndTheProblem) {
  EXPECT_EQ(ply_error("magic.ply", "obj\n"), ": not a PLY file (it does not start with \"ply\")");
  std::string truncated = binary_ply(false);
  truncated.resize(truncated.size() - 9);
  EXPECT_EQ(ply_error("short.ply", truncated), ": unexpected end of PLY data");
  std::string bad_index = ascii_ply();
  bad_index.replace(bad_index.find("7 3 0 4 1"), 9, "7 3 0 9 1");
  EXPECT_EQ(ply_error("index.ply", bad_index),
            ": PLY face 1 has vertex index 9, not one of the 5 vertices' indices");
  EXPECT_EQ(ply_error("format.ply", "ply\nformat binary 1.0\nend_header\n"),
            ": unknown PLY format 'binary'");
  EXPECT_EQ(ply_error("prop.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty fixed x\nend_header\n"),
            ": bad PLY header line 4: 'property fixed x'");
  EXPECT_EQ(ply_error("noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"),
            ": PLY vertex element lacks x, y or z");
  EXPECT_EQ(ply_error("number.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n1 2 abc\n"),
            ": bad number 'abc' in PLY data");
  EXPECT_THROW(read_ply(temp_path("missing.ply")), PlyError);
}

// The reproducers that fuzzing found (issue 12): each was a crash, undefined behaviour, an
// allocation of gigabytes or an endless loop before it became an error.
const char* kTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar {} vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n";

TEST(PlyReader, HostileNumbersAreErrors) {
  std::string header = fmt::format(fmt::runtime(kTriangleHeader), "int");
  std::string float_header = fmt::format(fmt::runtime(kTriangleHeader), "float");
  EXPECT_EQ(ply_error("nan_index.ply", header + "3 0 1 nan\n"),
            ": PLY face 0 has vertex index nan, not one of the 3 vertices' indices");
  EXPECT_EQ(ply_error("float_index.ply", float_header + "3 0 1 1.5\n"),
            ": PLY face 0 has vertex index 1.5, not one of the 3 vertices' indices");
  EXPECT_EQ(ply_error("nan_count.ply", header + "nan 0 1 2\n"),
            ": PLY list 'vertex_indices' has length nan, which is not a whole number within the "
            "7 bytes left in the file");
  EXPECT_EQ(ply_error("inf_count.ply", header + "inf 0 1 2\n"),
            ": PLY list 'vertex_indices' has length inf, which is not a whole number within the "
            "7 bytes left in the file");
  EXPECT_EQ(ply_error("huge_count.ply", header + "1.8e28 0 1 2\n"),
            ": PLY list 'vertex_indices' has length 1.8e+28, which is not a whole number within "
            "the 7 bytes left in the file");
  std::string nan_vertex = header + "3 0 1 2\n";
  nan_vertex.replace(nan_vertex.find("1 0 0"), 5, "1 nan 0");
  EXPECT_EQ(ply_error("nan_vertex.ply", nan_vertex),
            ": PLY vertex 1 has a value that is not a finite number");
}

TEST(PlyReader, HeaderCountsAreCheckedAgainstTheFileSize) {
  // 10^8 vertices of three floats need at least 6e8 bytes in ASCII, 1.2e9 in binary.
  EXPECT_EQ(ply_error("many.ply", "ply\nformat ascii 1.0\nelement vertex 100000000\n"
                                  "property float x\nproperty float y\nproperty float z\n"
                                  "end_header\n0 0 0\n"),
            ": the PLY header's element counts need at least 599999999 bytes of data, but the "
            "file has 6");
  EXPECT_EQ(ply_error("many_binary.ply",
                      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                      "property float x\nproperty float y\nproperty float z\nend_header\n"),
            ": the PLY header's element counts need at least 48000000000 bytes of data, but the "
            "file has 0");
  // Property-less elements take no bytes whatever their count, and are passed over at once.
  std::string empty_elements = fmt::format(fmt::runtime(kTriangleHeader), "int");
  empty_elements.insert(empty_elements.find("end_header"),
                        "element nothing 9000000000000000000\n");
  PlyMesh mesh = [&] {
    write_file(temp_path("empty_elements.ply"), empty_elements + "3 0 1 2\n");
    return read_ply(temp_path("empty_elements.ply"));
  }();
  EXPECT_EQ(mesh.indices.size(), 3u);
}

TEST(PlyReader, ADirectoryIsAnErrorThatSaysSo) {
  std::filesystem::create_directories(temp_path("folder.ply"));
  EXPECT_EQ(ply_error_for_path(temp_path("folder.ply")),
            ": cannot read PLY file: it is a directory");
}

TEST(PlyMeshShape, ResolvesAgainstTheSceneFolderAndReportsAtTheFilename) {
  write_file(temp_path("mesh.ply"), ascii_ply());
  ShapeContext ctx;
  ctx.search_directory = testing::TempDir();
  auto g = test::make_shape("plymesh", {string_param("filename", "mesh.ply")}, ctx);
  ASSERT_TRUE(g->mesh());
  EXPECT_EQ(g->primitive_count(), 3u);
  EXPECT_NEAR(g->total_area(), 1.5, 1e-6);

  std::string message = test::scene_error([&] {
    test::make_shape("plymesh", {string_param("filename", "absent.ply", 5)}, ctx);
  });
  EXPECT_EQ(message, "s.pbrt:5:5: error: " + temp_path("absent.ply") +
                         ": cannot read PLY file: No such file or directory");
}

}  // namespace
}  // namespace entropic
