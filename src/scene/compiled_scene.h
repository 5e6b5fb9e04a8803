// Private to src/scene: the render-space data that Scene::commit() builds and hits read.
#pragma once

#include "lancer/accel/embree_accel.h"
#include "lancer/scene/scene.h"

#include <deque>
#include <vector>

namespace lancer {

/// Mesh data in the space Embree sees it: render space when baked, object space when instanced.
struct CompiledMesh {
  std::vector<Vec3> positions;  // one padding element past the end, for Embree's 16-byte reads
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  std::vector<Vec2> uvs1;
  std::vector<Vec4> colors;
  std::vector<Vec4> tangents;
  std::vector<uint32_t> indices;
  std::vector<std::vector<Vec3>> motion_steps;  // vertex motion, each padded like positions
  size_t vertex_count() const { return positions.empty() ? 0 : positions.size() - 1; }
};

/// Where an instanced object sits in render space.
struct Placement {
  Mat4 render_from_object{1.0f};
  Mat4 object_from_render{1.0f};
  Mat3 normal_from_object{1.0f};  // inverse transpose of the linear part
};

/// One top-level object; its index is the Embree geometry id.
struct CompiledObject {
  GeometryKind kind = GeometryKind::Mesh;
  uint32_t geometry = 0;  // into meshes or spheres
  uint32_t material = 0;
  bool instanced = false;
  bool needs_uv = false;  // its material reads a texture (analytic shapes skip the uv otherwise)
  Placement placement;  // instanced objects (at shutter open when moving)
  std::vector<InstanceStep> motion;  // rigid motion steps over the shutter (render space)
};

/// The transform of a moving instance at ray time t in [0, 1], interpolated as Embree does.
Mat4 motion_transform(const std::vector<InstanceStep>& steps, float t);

/// What a mesh's hit filter needs: its uvs, normals and vertex colours, its material's coverage,
/// whether its back faces are culled.
struct SurfaceFilter {
  const CompiledMesh* mesh = nullptr;
  const Material* material = nullptr;
  const Texture* texture = nullptr;  // base colour texture (alpha channel), may be null
  bool alpha = false;                // MASK or BLEND coverage
  bool cull_back = false;            // invisible from behind, to every kind of ray
  HitFilter filter;
};

struct Scene::Compiled {
  DVec3 origin{0.0};
  std::deque<CompiledMesh> meshes;   // stable addresses (Embree shares the buffers)
  std::deque<SurfaceFilter> filters;
  std::deque<AccelSphere> spheres;  // stable addresses (Embree callbacks read them)
  std::deque<AccelDisk> disks;
  std::vector<RenderLight> lights;        // delta lights, then area lights
  std::vector<uint32_t> area_lights;      // indices into lights
  std::vector<float> area_light_cdf;      // cumulative power of area_lights, normalised
  std::vector<int32_t> light_of_object;   // index into lights, -1 for objects that are not lights
  int32_t environment_light = -1;         // index into lights (the last area light), -1 = none
  std::vector<CompiledObject> objects;
  CameraRays camera;
  bool motion = false;
  MediumStack camera_media;
  EmbreeAccel accel;

  explicit Compiled(const AccelOptions& options) : accel(options) {}
};

}  // namespace lancer
