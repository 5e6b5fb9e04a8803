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

enum class GeometryKind : uint8_t { Mesh, Sphere };

/// One placed shape. Several shapes may share one mesh: it is then built once and instanced.
struct Shape {
  std::string name;
  GeometryKind kind = GeometryKind::Mesh;
  uint32_t geometry = 0;  // index into Scene::meshes or Scene::spheres
  uint32_t material = 0;  // index into Scene::materials
  DMat4 world_from_object{1.0};
};

}  // namespace lancer
