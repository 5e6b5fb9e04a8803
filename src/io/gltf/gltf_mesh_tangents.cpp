// Tangent generation: accumulate each triangle's dp/du and dp/dv on its vertices, then
// orthogonalise against the normal; and the change of tangent frame under a uv transform.
#include "io/gltf/gltf_mesh_tangents.h"

#include <cmath>

namespace lancer::gltf {

void generate_tangents(TriangleMesh& mesh, const UvMapping& map) {
  const std::vector<Vec2>& set = map.set == 1 ? mesh.uvs1 : mesh.uvs;
  if (set.size() != mesh.positions.size()) return;
  std::vector<Vec2> uvs(set.size());
  for (size_t i = 0; i < set.size(); ++i) uvs[i] = map.apply(set[i]);
  std::vector<Vec3> tan(mesh.positions.size(), Vec3(0.0f)), bit(mesh.positions.size(), Vec3(0.0f));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    const Vec3 e1 = mesh.positions[b] - mesh.positions[a], e2 = mesh.positions[c] - mesh.positions[a];
    const Vec2 d1 = uvs[b] - uvs[a], d2 = uvs[c] - uvs[a];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-20f) continue;
    const float r = 1.0f / det;
    const Vec3 t = (e1 * d2.y - e2 * d1.y) * r, bt = (e2 * d1.x - e1 * d2.x) * r;
    if (!std::isfinite(glm::dot(t, t)) || !std::isfinite(glm::dot(bt, bt))) continue;  // near-degenerate uvs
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
    if (!(len > 0.0f) || !std::isfinite(len)) {
      mesh.tangents[v] = Vec4(0.0f);
      continue;
    }
    t /= len;
    const float w = glm::dot(n, n) > 0.0f && glm::dot(glm::cross(n, t), bit[v]) < 0.0f ? -1.0f : 1.0f;
    mesh.tangents[v] = Vec4(t, w);
  }
}

void transform_tangents(TriangleMesh& mesh, const UvMapping& map) {
  const float a = map.row_u.x, b = map.row_u.y, c = map.row_v.x, d = map.row_v.y;
  const float det = a * d - b * c;
  if (mesh.normals.size() != mesh.tangents.size() || (a == 1.0f && b == 0.0f && c == 0.0f && d == 1.0f)) return;
  if (!(std::abs(det) > 0.0f)) return;  // a singular transform: the texture is constant along a line, keep the frame
  for (size_t i = 0; i < mesh.tangents.size(); ++i) {
    const Vec3 n = mesh.normals[i], t(mesh.tangents[i]);
    if (mesh.tangents[i].w == 0.0f || glm::dot(t, t) == 0.0f) continue;
    const Vec3 bt = mesh.tangents[i].w * glm::cross(n, t);
    const Vec3 t2 = (d * t - c * bt) / det, b2 = (a * bt - b * t) / det;
    const float len = glm::length(t2);
    if (!(len > 0.0f) || !std::isfinite(len)) continue;
    mesh.tangents[i] = Vec4(t2 / len, glm::dot(glm::cross(n, t2), b2) < 0.0f ? -1.0f : 1.0f);
  }
}

}  // namespace lancer::gltf
