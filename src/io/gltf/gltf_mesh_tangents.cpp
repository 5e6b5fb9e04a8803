// Tangent generation in MikkTSpace's manner: each triangle's dp/du, projected onto the vertex
// normal's plane, normalised and weighted by the triangle's angle at the vertex; the bitangent
// sign follows glTF, whose normal maps have +Y up in the image while v grows downwards, so the
// bitangent cross(n, t) w points along -dp/dv (a TANGENT of (1, 0, 0, 1) on a quad with u along
// +x and v along -y, as glTF files and Blender's exporter write it). And the change of tangent
// frame under a uv transform.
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

void generate_tangents(TriangleMesh& mesh, const UvMapping& map) {
  const std::vector<Vec2>& set = map.set == 1 ? mesh.uvs1 : mesh.uvs;
  if (set.size() != mesh.positions.size()) return;
  std::vector<Vec2> uvs(set.size());
  for (size_t i = 0; i < set.size(); ++i) uvs[i] = map.apply(set[i]);
  const bool has_normals = mesh.normals.size() == mesh.positions.size();
  std::vector<Vec3> tan(mesh.positions.size(), Vec3(0.0f));
  std::vector<float> orientation(mesh.positions.size(), 0.0f);  // sum of the faces' signs, angle-weighted
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t v[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    const Vec3 e1 = mesh.positions[v[1]] - mesh.positions[v[0]], e2 = mesh.positions[v[2]] - mesh.positions[v[0]];
    const Vec2 d1 = uvs[v[1]] - uvs[v[0]], d2 = uvs[v[2]] - uvs[v[0]];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) continue;
    const Vec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
    if (!std::isfinite(glm::dot(dpdu, dpdu)) || !std::isfinite(glm::dot(dpdv, dpdv))) continue;  // near-degenerate uvs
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

void transform_tangents(TriangleMesh& mesh, const UvMapping& map) {
  const float a = map.row_u.x, b = map.row_u.y, c = map.row_v.x, d = map.row_v.y;
  const float det = a * d - b * c;
  if (mesh.normals.size() != mesh.tangents.size() || (a == 1.0f && b == 0.0f && c == 0.0f && d == 1.0f)) return;
  if (!(std::abs(det) > 0.0f)) return;  // a singular transform: the texture is constant along a line, keep the frame
  for (size_t i = 0; i < mesh.tangents.size(); ++i) {
    const Vec3 n = mesh.normals[i], t(mesh.tangents[i]);
    if (mesh.tangents[i].w == 0.0f || glm::dot(t, t) == 0.0f) continue;
    // glTF's bitangent points along -dp/dv; with dp/dv = -bt, the chain rule through the inverse
    // of [[a, b], [c, d]] gives dp/du' = (d t + c bt) / det and -dp/dv' = (b t + a bt) / det
    const Vec3 bt = mesh.tangents[i].w * glm::cross(n, t);
    const Vec3 t2 = (d * t + c * bt) / det, b2 = (a * bt + b * t) / det;
    const float len = glm::length(t2);
    if (!(len > 0.0f) || !std::isfinite(len)) continue;
    mesh.tangents[i] = Vec4(t2 / len, glm::dot(glm::cross(n, t2), b2) < 0.0f ? -1.0f : 1.0f);
  }
}

}  // namespace lancer::gltf
