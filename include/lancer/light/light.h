// The lights of a committed scene, in render space: each kind keeps the same contract (sample
// from a point, density of a direction or of a point found by a ray, power for choosing among
// lights), dispatched here.
#pragma once

#include "lancer/light/directional_light.h"
#include "lancer/light/disk_light.h"
#include "lancer/light/environment_light.h"
#include "lancer/light/point_light.h"
#include "lancer/light/rectangle_light.h"
#include "lancer/light/sphere_light.h"
#include "lancer/light/triangle_mesh_light.h"

#include <variant>

namespace lancer {

using RenderLight =
    std::variant<PointLight, SpotLight, DirectionalLight, RectangleLight, DiskLight, SphereLight, TriangleMeshLight, EnvironmentLight>;

/// Point, spot and directional lights: found only by light sampling.
bool is_delta(const RenderLight& l);
/// The emission of an area light on a surface (null for delta and environment lights).
const AreaEmission* area_emission(const RenderLight& l);
float power(const RenderLight& l);

/// A sample of the light seen from x, with uniforms u (and u_pick for the triangle of a mesh).
LightSample sample_light(const RenderLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u,
                         float u_pick, LightSampling strategy);
/// Solid-angle density at x of sampling the area-light point y (found by a ray); 0 for delta and
/// environment lights (light_pdf_direction gives the environment's).
float light_pdf(const RenderLight& l, const Vec3& x, const LightHit& y, LightSampling strategy);
/// Solid-angle density at x of sampling direction wi (the nearest point of the light along it).
float light_pdf_direction(const RenderLight& l, const Vec3& x, const Vec3& wi, LightSampling strategy);

}  // namespace lancer
