// Tangent generation in MikkTSpace's manner: each triangle's dp/du, projected onto the vertex
// normal's plane, normalised and weighted by the triangle's angle at the vertex; the bitangent
// sign follows glTF, whose normal maps have +Y up in the image while v grows downwards, so the
// bitangent cross(n, t) w points along -dp/dv (a TANGENT of (1, 0, 0, 1) on a quad with u along
// +x and v along -y, as glTF files and Blender's exporter write it).
#include "io/gltf/gltf_mesh_tangents.h"

#include <algorithm>
#include <cmath>

namespace lancer::gltf {
namespace {

float angle_between(const Vec3& a, const Vec3& b) {
  const float la = glm::length(a), lb = glm::length(b);
  if (!(la > 0.0f) || !(lb > 0.0f)) return 0.0f;
  return std::acos(glm::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
}

}  // namespace

void generate_tangents(TriangleMesh& mesh) {
  if (mesh.uvs.size() != mesh.positions.size()) return;
  const bool has_normals = mesh.normals.size() == mesh.positions.size();
  std::vector<Vec3> tan(mesh.positions.size(), Vec3(0.0f));
  std::vector<float> orientation(mesh.positions.size(), 0.0f);  // sum of the faces' signs, angle-weighted
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t v[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    const Vec3 e1 = mesh.positions[v[1]] - mesh.positions[v[0]], e2 = mesh.positions[v[2]] - mesh.positions[v[0]];
    const Vec2 d1 = mesh.uvs[v[1]] - mesh.uvs[v[0]], d2 = mesh.uvs[v[2]] - mesh.uvs[v[0]];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) continue;
    const Vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
    const Vec3 face_n = glm::cross(e1, e2);
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = v[k];
      const Vec3& pa = mesh.positions[a];
      const float angle = angle_between(mesh.positions[v[(k + 1) % 3]] - pa, mesh.positions[v[(k + 2) % 3]] - pa);
      const Vec3 n = has_normals ? mesh.normals[a] : face_n;
      Vec3 t = dpdu - n * (glm::dot(n, dpdu) / std::max(glm::dot(n, n), 1e-30f));
      const float len = glm::length(t);
      if (!(len > 0.0f) || !std::isfinite(len)) continue;
      t /= len;
      tan[a] += angle * t;
      // glTF: cross(n, t) w = -dp/dv (texture up = -v)
      orientation[a] += angle * (glm::dot(glm::cross(n, t), dpdv) < 0.0f ? 1.0f : -1.0f);
    }
  }
  mesh.tangents.resize(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 n = has_normals ? mesh.normals[v] : Vec3(0.0f);
    Vec3 t = tan[v];
    if (glm::dot(n, n) > 0.0f) t -= n * (glm::dot(n, t) / glm::dot(n, n));
    const float len = glm::length(t);
    if (!(len > 0.0f) || !std::isfinite(len)) {
      mesh.tangents[v] = Vec4(0.0f);
      continue;
    }
    mesh.tangents[v] = Vec4(t / len, orientation[v] < 0.0f ? -1.0f : 1.0f);
  }
}

}  // namespace lancer::gltf
