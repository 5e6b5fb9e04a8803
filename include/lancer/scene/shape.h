// A shape in the scene: which geometry (a mesh or an analytic sphere), its material and transform.
#pragma once

#include "lancer/core/math.h"
#include "lancer/texture/shape_uv.h"

#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lancer {

/// An analytic sphere in object space.
struct Sphere {
  DVec3 center{0.0};
  double radius = 1.0;
};

/// An analytic disk in object space: centre, unit normal (its front side), radius.
struct Disk {
  DVec3 center{0.0};
  DVec3 normal{0.0, 0.0, 1.0};
  double radius = 1.0;
};

enum class GeometryKind : uint8_t { Mesh, Sphere, Disk };

/// A rigid transform at one time: world_from_object = T(translation) R(rotation) S(scale).
struct TransformKey {
  double time = 0.0;  // seconds
  DVec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  DVec3 scale{1.0};
};

/// Interpolates keys (sorted by time) at `time`: translation and scale linearly, rotation by
/// slerp; clamps outside the keys.
TransformKey interpolate_keys(const std::vector<TransformKey>& keys, double time);
DMat4 key_matrix(const TransformKey& k);

/// One placed shape. Several shapes may share one mesh: it is then built once and instanced.
struct Shape {
  std::string name;
  GeometryKind kind = GeometryKind::Mesh;
  uint32_t geometry = 0;  // index into Scene::meshes, Scene::spheres or Scene::disks
  uint32_t material = 0;  // index into Scene::materials
  DMat4 world_from_object{1.0};
  std::vector<TransformKey> motion;  // rigid motion over the shutter; replaces world_from_object when set

  /// The transform at `time` (seconds): world_from_object, or the motion keys interpolated.
  DMat4 world_at(double time) const { return motion.empty() ? world_from_object : key_matrix(interpolate_keys(motion, time)); }
};

}  // namespace lancer
