// Triangle meshes in object space: positions, optional per-vertex normals and uvs, indices.
#pragma once

#include "lancer/core/math.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lancer {

struct TriangleMesh {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;     // empty, or one per position (shading normals)
  std::vector<Vec2> uvs;         // empty, or one per position
  std::vector<Vec2> uvs1;        // a second uv set (Material::UvMapping::set 1): empty, or one per position
  std::vector<Vec4> colors;      // vertex colours (linear RGBA, multiply the base colour and coverage): empty, or one per position
  std::vector<Vec4> tangents;    // empty, or one per position: xyz tangent (along +u), w = bitangent sign
  std::vector<uint32_t> indices; // three per triangle, counter-clockwise = front
  std::vector<std::vector<Vec3>> motion_positions;  // vertex motion: positions at evenly spaced
                                                    // times over the shutter (first = positions)

  size_t triangle_count() const { return indices.size() / 3; }
};

/// An axis-aligned box [lo, hi] as 12 triangles with outward faces.
TriangleMesh make_box_mesh(const Vec3& lo, const Vec3& hi);

/// A parallelogram p0, p1, p2 = p1 + p3 - p0, p3 as two triangles; front = cross(p1-p0, p3-p0).
TriangleMesh make_quad_mesh(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3);

}  // namespace lancer
