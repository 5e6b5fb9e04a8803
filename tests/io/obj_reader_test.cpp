// OBJ parsing: polygons, index forms, negative indices, and errors with line numbers.
#include "lancer/core/error.h"
#include "lancer/io/obj_reader.h"

#include <gtest/gtest.h>

#include <string>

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
  // within one face the first vertex's index is checked before the second vertex's syntax
  EXPECT_EQ(error_of("v 0 0 0\nf 7 1/x 1\n"), "bad.obj:2: position index 7 is out of range (have 1)");
  EXPECT_EQ(error_of("v 0 0 0\nf 1 1/x 1\n"), "bad.obj:2: expected a texture index in 'f'");
}

// A strip of n quads written as v / vt / vn / f groups, each face using relative (negative) indices to
// the lines just above it: a file of a few MB whose relative indices and vertex table must hold over
// its whole length. Checked against the closed form of the strip (not against lancer).
std::string strip_obj(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) s += "v " + std::to_string(i) + " " + std::to_string(k & 1) + " " + std::to_string(k >> 1) + "\n";
    s += "vt 0.5 " + std::to_string(i) + "\nvn 0 0 1\n";
    s += "f -4/-1/-1 -3/-1/-1 -1/-1/-1 -2/-1/-1\n";
  }
  return s;
}

TEST(ObjReader, RelativeIndicesResolveThroughALargeFile) {
  const int n = 40000;  // about 2.9 MB of text
  const std::string text = strip_obj(n);
  ASSERT_GT(text.size(), size_t(2) << 20);
  const TriangleMesh m = parse_obj(text, "strip.obj");
  ASSERT_EQ(m.triangle_count(), size_t(2 * n));
  ASSERT_EQ(m.positions.size(), size_t(4 * n));  // no two face vertices share (position, uv, normal)
  for (int i = 0; i < n; ++i) {
    // the first triangle of quad i is its vertices 0, 1, 3 in order of first use: (i,0,0), (i,1,0), (i,1,1)
    const uint32_t* t = &m.indices[size_t(6 * i)];
    EXPECT_EQ(m.positions[t[0]], Vec3(float(i), 0, 0)) << i;
    EXPECT_EQ(m.positions[t[1]], Vec3(float(i), 1, 0)) << i;
    EXPECT_EQ(m.positions[t[2]], Vec3(float(i), 1, 1)) << i;
    EXPECT_EQ(m.uvs[t[0]], Vec2(0.5f, float(i))) << i;
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(ObjReader, ErrorsLateInALargeFileNameTheirLineAndTheFirstErrorWins) {
  const int n = 40000;  // 4 lines per quad group + 2 + 1 = 7 lines each
  const std::string good = strip_obj(n);
  const size_t lines = size_t(7 * n);
  EXPECT_EQ(error_of(good + "bogus\n"), "bad.obj:" + std::to_string(lines + 1) + ": unknown statement 'bogus'");
  // an index error early in the file comes before a syntax error at its end
  std::string text = strip_obj(n / 4) + "f 1 2 999999999\n" + strip_obj(n) + "v 1 2\n";
  EXPECT_EQ(error_of(text), "bad.obj:" + std::to_string(7 * (n / 4) + 1) + ": position index 999999999 is out of range (have " +
                                std::to_string(4 * (n / 4)) + ")");
  // and a syntax error early in the file comes before an index error later
  text = strip_obj(n / 4) + "v 1 2\n" + strip_obj(n) + "f 0 1 2\n";
  EXPECT_EQ(error_of(text), "bad.obj:" + std::to_string(7 * (n / 4) + 1) + ": expected 3 numbers after 'v'");
}

}  // namespace
}  // namespace lancer
