// A shape in the scene: which geometry (a mesh or an analytic sphere), its material and transform.
#pragma once

#include "lancer/core/math.h"

#include <cstdint>
#include <string>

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

/// One placed shape. Several shapes may share one mesh: it is then built once and instanced.
struct Shape {
  std::string name;
  GeometryKind kind = GeometryKind::Mesh;
  uint32_t geometry = 0;  // index into Scene::meshes, Scene::spheres or Scene::disks
  uint32_t material = 0;  // index into Scene::materials
  DMat4 world_from_object{1.0};
};

}  // namespace lancer
