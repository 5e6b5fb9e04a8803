// OBJ parsing: polygons, index forms, negative indices, and errors with line numbers.
#include "lancer/core/error.h"
#include "lancer/io/obj_reader.h"

#include <gtest/gtest.h>

namespace lancer {
namespace {

TEST(ObjReader, ReadsQuadsAsTwoTrianglesWithNormals) {
  const TriangleMesh m = parse_obj(
      "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1 4/1/1\n", "q.obj");
  EXPECT_EQ(m.triangle_count(), 2u);
  EXPECT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.normals.size(), 4u);
  EXPECT_EQ(m.normals[2], Vec3(0, 0, 1));
  EXPECT_EQ(m.uvs.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(ObjReader, NegativeAndPositionOnlyIndices) {
  const TriangleMesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nf 1 2 3\n", "n.obj");
  EXPECT_EQ(m.triangle_count(), 2u);
  EXPECT_TRUE(m.normals.empty());
  EXPECT_TRUE(m.uvs.empty());
  EXPECT_EQ(m.positions.size(), 3u);  // shared vertices de-duplicated
}

std::string error_of(const std::string& text) {
  try {
    parse_obj(text, "bad.obj");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ObjReader, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "bad.obj:4: position index 4 is out of range (have 3)");
  EXPECT_EQ(error_of("v 0 0\n"), "bad.obj:1: expected 3 numbers after 'v'");
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nf 1 2\n"), "bad.obj:3: a face needs at least 3 vertices");
  EXPECT_EQ(error_of("v 0 0 0\nbogus 1\n"), "bad.obj:2: unknown statement 'bogus'");
  EXPECT_EQ(error_of("v 0 0 0\n"), "bad.obj: no faces");
}

}  // namespace
}  // namespace lancer
