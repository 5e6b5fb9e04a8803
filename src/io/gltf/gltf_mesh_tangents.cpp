// Tangent generation: accumulate each triangle's dp/du and dp/dv on its vertices, then
// orthogonalise against the normal.
#include "io/gltf/gltf_mesh_tangents.h"

#include <cmath>

namespace lancer::gltf {

void generate_tangents(TriangleMesh& mesh) {
  if (mesh.uvs.size() != mesh.positions.size()) return;
  std::vector<Vec3> tan(mesh.positions.size(), Vec3(0.0f)), bit(mesh.positions.size(), Vec3(0.0f));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    const Vec3 e1 = mesh.positions[b] - mesh.positions[a], e2 = mesh.positions[c] - mesh.positions[a];
    const Vec2 d1 = mesh.uvs[b] - mesh.uvs[a], d2 = mesh.uvs[c] - mesh.uvs[a];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-20f) continue;
    const float r = 1.0f / det;
    const Vec3 t = (e1 * d2.y - e2 * d1.y) * r, bt = (e2 * d1.x - e1 * d2.x) * r;
    for (uint32_t v : {a, b, c}) {
      tan[v] += t;
      bit[v] += bt;
    }
  }
  mesh.tangents.resize(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    Vec3 n = mesh.normals.size() == mesh.positions.size() ? mesh.normals[v] : Vec3(0.0f);
    Vec3 t = tan[v];
    if (glm::dot(n, n) > 0.0f) t -= n * glm::dot(n, t);
    const float len = glm::length(t);
    if (!(len > 0.0f)) {
      mesh.tangents[v] = Vec4(0.0f);
      continue;
    }
    t /= len;
    const float w = glm::dot(n, n) > 0.0f && glm::dot(glm::cross(n, t), bit[v]) < 0.0f ? -1.0f : 1.0f;
    mesh.tangents[v] = Vec4(t, w);
  }
}

}  // namespace lancer::gltf
