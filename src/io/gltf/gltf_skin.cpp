// Linear-blend skinning: each vertex is carried by the weighted sum of its joints' matrices.
#include "io/gltf/gltf_skin.h"

#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_primitive.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>

#include <cmath>

namespace lancer::gltf {

SkinInfluences read_influences(const Context& c, int mesh, int primitive, size_t nv, size_t joint_count) {
  const tinygltf::Primitive& p = c.model.meshes[size_t(mesh)].primitives[size_t(primitive)];
  const std::string at = primitive_where(c, mesh, primitive);
  std::vector<std::vector<float>> joints, weights;
  for (int set = 0;; ++set) {
    const int j = attribute(p, fmt::format("JOINTS_{}", set)), w = attribute(p, fmt::format("WEIGHTS_{}", set));
    if (j < 0 || w < 0) break;
    joints.push_back(read_floats(c.model, j, 4, c.file));
    weights.push_back(read_floats(c.model, w, 4, c.file, true));
    if (joints.back().size() != nv * 4 || weights.back().size() != nv * 4) {
      throw SceneError(fmt::format("{}: JOINTS_{} / WEIGHTS_{} do not have one element per vertex", at, set, set));
    }
  }
  if (joints.empty()) warn_once("gltf-skin-no-joints", fmt::format("{}: a skinned primitive without JOINTS_0 / WEIGHTS_0 (not skinned)", at));
  SkinInfluences inf;
  inf.first.reserve(nv + 1);
  bool bad_joint = false;
  for (size_t v = 0; v < nv; ++v) {
    inf.first.push_back(uint32_t(inf.joint.size()));
    double sum = 0.0;
    const size_t begin = inf.joint.size();
    for (size_t s = 0; s < joints.size(); ++s) {
      for (size_t i = 0; i < 4; ++i) {
        const float w = weights[s][v * 4 + i], j = joints[s][v * 4 + i];
        if (!(w > 0.0f)) continue;
        if (!(j >= 0.0f) || size_t(j) >= joint_count) {
          bad_joint = true;
          continue;
        }
        inf.joint.push_back(uint32_t(j));
        inf.weight.push_back(w);
        sum += w;
      }
    }
    // the spec asks for weights summing to 1; quantised ones are close: renormalise
    for (size_t i = begin; i < inf.weight.size(); ++i) inf.weight[i] = float(inf.weight[i] / sum);
  }
  inf.first.push_back(uint32_t(inf.joint.size()));
  if (bad_joint) warn_once("gltf-skin-joint", fmt::format("{}: a vertex names a joint the skin does not have (that influence is dropped)", at));
  return inf;
}

std::vector<DMat4> joint_matrices(Context& c, int skin_index, size_t k) {
  const tinygltf::Skin& skin = c.model.skins[size_t(skin_index)];
  std::vector<float> ibm;
  if (skin.inverseBindMatrices >= 0) ibm = read_floats(c.model, skin.inverseBindMatrices, 16, c.file);
  std::vector<DMat4> out;
  out.reserve(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    const int node = skin.joints[j];
    if (node < 0 || size_t(node) >= c.model.nodes.size()) {
      throw SceneError(fmt::format("{}: joint {} names node {}, which does not exist", where(c, "skins", skin_index, skin.name), j, node));
    }
    DMat4 inverse_bind(1.0);
    if (ibm.size() >= (j + 1) * 16)
      for (int i = 0; i < 16; ++i) inverse_bind[i / 4][i % 4] = ibm[j * 16 + size_t(i)];  // column-major
    out.push_back(world_poses(c, node)[k] * inverse_bind);
  }
  return out;
}

void skin_mesh(const SkinInfluences& inf, const std::vector<DMat4>& joints, const DMat4& fallback, bool with_frames,
               TriangleMesh& mesh) {
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    DMat4 m(0.0);
    if (inf.first.size() > v + 1 && inf.first[v + 1] > inf.first[v]) {
      for (uint32_t i = inf.first[v]; i < inf.first[v + 1]; ++i) m += double(inf.weight[i]) * joints[inf.joint[i]];
    } else {
      m = fallback;
    }
    mesh.positions[v] = Vec3(DVec3(m * glm::dvec4(DVec3(mesh.positions[v]), 1.0)));
    if (!with_frames) continue;
    const glm::dmat3 lin(m);
    if (v < mesh.normals.size()) {
      // the cofactor matrix (det x inverse transpose, columns c1 x c2, c2 x c0, c0 x c1) is
      // defined for singular blends too; its sign is undone for mirroring ones
      const DVec3 nv(mesh.normals[v]);
      DVec3 n = glm::cross(lin[1], lin[2]) * nv.x + glm::cross(lin[2], lin[0]) * nv.y + glm::cross(lin[0], lin[1]) * nv.z;
      if (glm::determinant(lin) < 0.0) n = -n;
      const double len = glm::length(n);
      mesh.normals[v] = len > 0.0 && std::isfinite(len) ? Vec3(n / len) : Vec3(0.0f);
    }
    if (v < mesh.tangents.size()) {
      const DVec3 t = lin * DVec3(Vec3(mesh.tangents[v]));
      const double len = glm::length(t);
      mesh.tangents[v] = len > 0.0 && std::isfinite(len) ? Vec4(Vec3(t / len), mesh.tangents[v].w) : Vec4(0.0f);
    }
  }
}

}  // namespace lancer::gltf
