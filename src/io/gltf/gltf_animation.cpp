// glTF animation sampling (spec 3.11 and Appendix C for the cubic spline).
#include "io/gltf/gltf_animation.h"

#include "io/gltf/gltf_accessor.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>

namespace lancer::gltf {
namespace {

/// The track's value at t, with `n` components (quaternions slerped when `rotation`).
std::vector<double> sample(const Track& tr, double t, bool rotation) {
  const int n = tr.components;
  const bool cubic = tr.interpolation == "CUBICSPLINE";
  const size_t stride = size_t(cubic ? 3 * n : n);
  auto value = [&](size_t k, int part) {  // part: 0 in-tangent, 1 value, 2 out-tangent (cubic)
    std::vector<double> v(static_cast<size_t>(n));
    const size_t base = k * stride + size_t(cubic ? part * n : 0);
    for (int i = 0; i < n; ++i) v[size_t(i)] = tr.values[base + size_t(i)];
    return v;
  };
  if (t <= tr.times.front()) return value(0, 1);
  if (t >= tr.times.back()) return value(tr.times.size() - 1, 1);
  const size_t k = size_t(std::upper_bound(tr.times.begin(), tr.times.end(), float(t)) - tr.times.begin()) - 1;
  const double t0 = tr.times[k], t1 = tr.times[k + 1], dt = t1 - t0;
  const double s = dt > 0.0 ? (t - t0) / dt : 0.0;
  std::vector<double> out(static_cast<size_t>(n));
  if (tr.interpolation == "STEP") return value(k, 1);
  if (cubic) {
    const auto p0 = value(k, 1), m0 = value(k, 2), p1 = value(k + 1, 1), m1 = value(k + 1, 0);
    const double s2 = s * s, s3 = s2 * s;
    for (int i = 0; i < n; ++i) {
      out[size_t(i)] = (2 * s3 - 3 * s2 + 1) * p0[size_t(i)] + (s3 - 2 * s2 + s) * dt * m0[size_t(i)] +
                       (-2 * s3 + 3 * s2) * p1[size_t(i)] + (s3 - s2) * dt * m1[size_t(i)];
    }
    if (rotation) {
      const glm::dquat q = glm::normalize(glm::dquat(out[3], out[0], out[1], out[2]));
      out = {q.x, q.y, q.z, q.w};
    }
    return out;
  }
  const auto a = value(k, 1), b = value(k + 1, 1);
  if (rotation) {
    const glm::dquat q = glm::slerp(glm::dquat(a[3], a[0], a[1], a[2]), glm::dquat(b[3], b[0], b[1], b[2]), s);
    return {q.x, q.y, q.z, q.w};
  }
  for (int i = 0; i < n; ++i) out[size_t(i)] = a[size_t(i)] + s * (b[size_t(i)] - a[size_t(i)]);
  return out;
}

}  // namespace

std::vector<double> sample_track(const Track& track, double time) { return sample(track, time, false); }

std::map<int, NodeAnimation> read_animations(const tinygltf::Model& model, const std::string& file) {
  std::map<int, NodeAnimation> out;
  for (size_t ai = 0; ai < model.animations.size(); ++ai) {
    const tinygltf::Animation& a = model.animations[ai];
    for (size_t ci = 0; ci < a.channels.size(); ++ci) {
      const tinygltf::AnimationChannel& ch = a.channels[ci];
      const std::string at = fmt::format("{}: animations[{}].channels[{}]", file, ai, ci);
      if (ch.target_path != "translation" && ch.target_path != "rotation" && ch.target_path != "scale" && ch.target_path != "weights") {
        warn_once("gltf-anim-path", fmt::format("{}: animation path \"{}\" is not supported (ignored)", file, ch.target_path));
        continue;
      }
      if (ch.target_node < 0 || size_t(ch.target_node) >= model.nodes.size()) throw SceneError(at + ": target node does not exist");
      if (ch.sampler < 0 || size_t(ch.sampler) >= a.samplers.size()) throw SceneError(at + ": sampler does not exist");
      const tinygltf::AnimationSampler& s = a.samplers[size_t(ch.sampler)];
      Track tr;
      tr.interpolation = s.interpolation.empty() ? "LINEAR" : s.interpolation;
      tr.components = ch.target_path == "rotation" ? 4 : 3;
      const bool weights = ch.target_path == "weights";
      if (weights) {
        // one weight per morph target of the node's mesh, every key's weights in a row of SCALARs
        const int mesh = model.nodes[size_t(ch.target_node)].mesh;
        tr.components = mesh >= 0 && size_t(mesh) < model.meshes.size() && !model.meshes[size_t(mesh)].primitives.empty()
                            ? int(model.meshes[size_t(mesh)].primitives[0].targets.size()) : 0;
        if (tr.components == 0) {
          warn_once("gltf-anim-weights", fmt::format("{}: a weights animation targets a node without morph targets (ignored)", file));
          continue;
        }
      }
      tr.times = read_floats(model, s.input, 1, file);
      tr.values = read_floats(model, s.output, weights ? 1 : tr.components, file);
      const size_t per_key = size_t(tr.components) * (tr.interpolation == "CUBICSPLINE" ? 3 : 1);
      if (tr.times.empty() || tr.values.size() != tr.times.size() * per_key) {
        throw SceneError(fmt::format("{}: {} keys but {} output values", at, tr.times.size(), tr.values.size() / size_t(tr.components)));
      }
      if (!std::is_sorted(tr.times.begin(), tr.times.end())) throw SceneError(at + ": input times are not increasing");
      NodeAnimation& na = out[ch.target_node];
      if (ch.target_path == "translation") na.translation = tr;
      else if (ch.target_path == "rotation") na.rotation = tr;
      else if (ch.target_path == "scale") na.scale = tr;
      else na.weights = tr;
    }
  }
  return out;
}

DMat4 animated_local(const tinygltf::Node& n, const NodeAnimation& anim, double time) {
  DVec3 t(0.0), s(1.0);
  glm::dquat r(1.0, 0.0, 0.0, 0.0);
  if (n.translation.size() == 3) t = DVec3(n.translation[0], n.translation[1], n.translation[2]);
  if (n.rotation.size() == 4) r = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
  if (n.scale.size() == 3) s = DVec3(n.scale[0], n.scale[1], n.scale[2]);
  if (!anim.translation.times.empty()) {
    const auto v = sample(anim.translation, time, false);
    t = DVec3(v[0], v[1], v[2]);
  }
  if (!anim.rotation.times.empty()) {
    const auto v = sample(anim.rotation, time, true);
    r = glm::dquat(v[3], v[0], v[1], v[2]);
  }
  if (!anim.scale.times.empty()) {
    const auto v = sample(anim.scale, time, false);
    s = DVec3(v[0], v[1], v[2]);
  }
  return glm::scale(glm::translate(DMat4(1.0), t) * glm::mat4_cast(glm::normalize(r)), s);
}

}  // namespace lancer::gltf
