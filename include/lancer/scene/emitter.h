// Area lights in render space: emissive rectangles, disks, spheres and triangle meshes, with
// sampling of their area or of the solid angle they subtend.
#pragma once

#include "lancer/core/color.h"
#include "lancer/core/math.h"
#include "lancer/scene/texture.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lancer {

enum class EmitterKind : uint8_t { Rectangle, Disk, Sphere, Triangles };

/// How a point on an area light is chosen: uniformly by area, or uniformly in the solid angle
/// the light subtends (spherical rectangles, spherical triangles, the cone of a sphere; disks
/// always use area sampling).
enum class LightSampling : uint8_t { Area, SolidAngle };

bool parse_light_sampling(const std::string& name, LightSampling& s);
const char* light_sampling_name(LightSampling s);

struct EmitterTriangle {
  Vec3 p0, p1, p2;
  Vec2 uv0{0.0f}, uv1{0.0f}, uv2{0.0f};
  float area = 0.0f;
};

struct Emitter {
  EmitterKind kind = EmitterKind::Rectangle;
  Rgb radiance{0.0f};        // emitted radiance (x texture at the point when texture >= 0)
  int32_t texture = -1;
  bool two_sided = false;
  uint32_t object = 0;       // the scene object that shows the emitter
  // rectangle: corner + a edge_u + b edge_v, (a, b) in [0,1]^2, edges orthogonal
  Vec3 corner{0.0f}, edge_u{0.0f}, edge_v{0.0f};
  // disk and sphere
  Vec3 center{0.0f};
  float radius = 0.0f;
  Vec3 normal{0.0f, 0.0f, 1.0f};  // rectangle and disk front side
  Vec3 tangent{1.0f, 0.0f, 0.0f}, bitangent{0.0f, 1.0f, 0.0f};  // disk frame
  // triangle mesh, chosen by area
  std::vector<EmitterTriangle> triangles;
  std::vector<float> triangle_cdf;
  float area = 0.0f;
  float power = 0.0f;  // luminance x area x pi (x 2 when two-sided): for choosing among lights
};

/// A point on an emitter as seen from a shading point x.
struct EmitterSample {
  Vec3 p{0.0f}, p_error{0.0f}, n{0.0f};  // point, its error bound, emitter normal (front side)
  Vec3 wi{0.0f};                          // unit direction x -> p
  float distance = 0.0f;
  Rgb radiance{0.0f};                     // radiance leaving p towards x
  float pdf = 0.0f;                       // with respect to solid angle at x
};

/// Samples emitter e from x with uniforms u (and u_pick for a triangle mesh); false when no
/// light can arrive (x behind a one-sided light, inside a sphere light seen from the back, ...).
bool sample_emitter(const Emitter& e, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u, float u_pick,
                    LightSampling strategy, EmitterSample& out);

/// Solid-angle density at x with which sample_emitter returns point y (on primitive
/// `primitive` for triangle meshes, with its front normal n_y); 0 when it cannot.
float emitter_pdf(const Emitter& e, const Vec3& x, const Vec3& y, const Vec3& n_y, uint32_t primitive, LightSampling strategy);

/// Finishes an emitter's derived fields (area, power, triangle CDF, disk frame).
void prepare_emitter(Emitter& e);

}  // namespace lancer
