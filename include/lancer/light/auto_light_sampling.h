// `--light-sampling auto`: area or solid-angle sampling, chosen per shading point and light from
// where the point is (never from the random sample, so each choice's estimator stays unbiased).
#pragma once

#include "lancer/light/rectangle_light.h"
#include "lancer/light/triangle_mesh_light.h"

namespace lancer {

/// Auto's rule. Solid-angle sampling differs from area sampling by making the area-to-solid-angle
/// Jacobian cos(theta_light) / d^2 uniform over the light; over a planar light it is h / d^3 (h: the
/// point's height above the light's plane). Where it varies by less than this factor over the
/// light as seen from the point (far or small lights), area sampling has about the same variance
/// at a fraction of the cost of a spherical rectangle or triangle (a rectangle sample by area:
/// 267 instructions; by solid angle: 827, 1318 before 2026-12-17), so Auto samples by area there and by solid angle elsewhere. The factor 3 was measured
/// (docs/sampling.md, "Auto's threshold"): at 2 the penumbra scene, whose noise is visibility, paid
/// 40 % more time to an error for solid angles that did not lower it; above 3 the plane under a
/// large near light gave back solid-angle sampling's gain (its relMSE at 16 spp, against that at
/// 2: 2.1x at 3, 6x at 4, 16x at 5, 34x = area's from 8 on).
inline constexpr float auto_jacobian_ratio = 3.0f;

/// Auto's choice at a point whose squared distances to the nearest and farthest points of a
/// planar light are d_min2 and d_max2: solid angle when (d_max / d_min)^3 >= auto_jacobian_ratio.
LightSampling auto_light_sampling(float d_min2, float d_max2);

/// The strategy sample() and pdf() use at x: `strategy`, with Auto resolved.
LightSampling strategy_at(const RectangleLight& l, const Vec3& x, LightSampling strategy);
LightSampling strategy_at(const EmitterTriangle& t, const Vec3& x, LightSampling strategy);

}  // namespace lancer
