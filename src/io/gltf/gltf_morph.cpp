// Morph targets (glTF 2.0 spec 3.7.2.2): base + sum of weighted deltas, before skinning.
#include "io/gltf/gltf_morph.h"

#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_primitive.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>

#include <cmath>

namespace lancer::gltf {
namespace {

std::vector<Vec3> read_deltas(const Context& c, const std::map<std::string, int>& target, const char* name, size_t nv,
                              const std::string& at) {
  const auto it = target.find(name);
  std::vector<Vec3> out;
  if (it == target.end()) return out;
  const std::vector<float> v = read_floats(c.model, it->second, 3, c.file);
  if (v.size() / 3 != nv) throw SceneError(fmt::format("{}: target {} has {} elements, POSITION has {}", at, name, v.size() / 3, nv));
  out.reserve(nv);
  for (size_t i = 0; i + 2 < v.size(); i += 3) out.emplace_back(v[i], v[i + 1], v[i + 2]);
  return out;
}

}  // namespace

MorphTargets read_morph_targets(const Context& c, int mesh, int primitive, size_t nv) {
  const tinygltf::Primitive& p = c.model.meshes[size_t(mesh)].primitives[size_t(primitive)];
  MorphTargets t;
  for (size_t i = 0; i < p.targets.size(); ++i) {
    const std::string at = fmt::format("{}, targets[{}]", primitive_where(c, mesh, primitive), i);
    t.positions.push_back(read_deltas(c, p.targets[i], "POSITION", nv, at));
    t.normals.push_back(read_deltas(c, p.targets[i], "NORMAL", nv, at));
    t.tangents.push_back(read_deltas(c, p.targets[i], "TANGENT", nv, at));
    for (const auto& [name, accessor] : p.targets[i]) {
      if (name != "POSITION" && name != "NORMAL" && name != "TANGENT") {
        warn_once("gltf-morph-attr", fmt::format("{}: morph target attribute {} is not supported (ignored)", c.file, name));
      }
    }
  }
  return t;
}

std::vector<double> morph_weights(const Context& c, int node, size_t k, size_t count) {
  const tinygltf::Node& n = c.model.nodes[size_t(node)];
  std::vector<double> w(count, 0.0);
  const std::vector<double>& defaults = !n.weights.empty() ? n.weights : c.model.meshes[size_t(n.mesh)].weights;
  for (size_t i = 0; i < count && i < defaults.size(); ++i) w[i] = defaults[i];
  if (const auto anim = c.animations.find(node); anim != c.animations.end() && !anim->second.weights.times.empty()) {
    const std::vector<double> a = sample_track(anim->second.weights, c.times[k]);
    for (size_t i = 0; i < count && i < a.size(); ++i) w[i] = a[i];
  }
  for (double& x : w)
    if (!std::isfinite(x)) x = 0.0;
  return w;
}

void apply_morph(const MorphTargets& t, const std::vector<double>& w, bool with_frames, TriangleMesh& mesh) {
  for (size_t i = 0; i < t.count() && i < w.size(); ++i) {
    if (w[i] == 0.0) continue;
    const float wi = float(w[i]);
    for (size_t v = 0; v < t.positions[i].size(); ++v) mesh.positions[v] += wi * t.positions[i][v];
    if (!with_frames) continue;
    for (size_t v = 0; v < t.normals[i].size() && v < mesh.normals.size(); ++v) mesh.normals[v] += wi * t.normals[i][v];
    for (size_t v = 0; v < t.tangents[i].size() && v < mesh.tangents.size(); ++v) {
      mesh.tangents[v] += Vec4(wi * t.tangents[i][v], 0.0f);
    }
  }
  if (!with_frames) return;
  for (Vec3& n : mesh.normals) {
    const float len = glm::length(n);
    n = len > 0.0f && std::isfinite(len) ? n / len : Vec3(0.0f);
  }
  for (Vec4& tg : mesh.tangents) {
    const float len = glm::length(Vec3(tg));
    tg = len > 0.0f && std::isfinite(len) ? Vec4(Vec3(tg) / len, tg.w) : Vec4(0.0f);
  }
}

}  // namespace lancer::gltf
