// Built-in meshes for the native scene format's quad and box shapes.
#include "lancer/scene/mesh.h"

namespace lancer {

TriangleMesh make_quad_mesh(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  TriangleMesh mesh;
  mesh.positions = {p0, p1, p2, p3};
  mesh.uvs = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

TriangleMesh make_box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh mesh;
  // corner i has x from bit 0, y from bit 1, z from bit 2
  for (int i = 0; i < 8; ++i) {
    mesh.positions.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  }
  // each face as a quad a, b, c, d counter-clockwise seen from outside
  const uint32_t faces[6][4] = {
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
  };
  for (const auto& f : faces) {
    mesh.indices.insert(mesh.indices.end(), {f[0], f[1], f[2], f[0], f[2], f[3]});
  }
  return mesh;
}

}  // namespace lancer
