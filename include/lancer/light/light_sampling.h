// How a point on an area light is chosen, a setting every area light kind reads.
#pragma once

#include "lancer/core/math.h"

#include <cstdint>
#include <string>

namespace lancer {

/// How a point on an area light is chosen: uniformly by area, or uniformly in the solid angle
/// the light subtends (spherical rectangles, spherical triangles, the cone of a sphere; disks
/// always use area sampling); Auto picks one of the two per shading point and light, from where
/// the point is (never from the random sample, so each choice's estimator stays unbiased).
enum class LightSampling : uint8_t { Area, SolidAngle, Auto };
bool parse_light_sampling(const std::string& name, LightSampling& s);
const char* light_sampling_name(LightSampling s);

/// Auto's threshold: a planar emitter whose approximate solid angle seen from the shading point,
/// area |cos theta_light| / distance^2 to its centre, is at least this many steradians is sampled
/// by solid angle, a smaller one by area (about 8 times cheaper a sample; below it the two pdfs
/// differ little over the light, so area sampling's variance is about the same).
inline constexpr float auto_solid_angle_threshold = 0.5f;

/// The strategy used at x for a planar emitter (area, centre, unit normal): s itself unless s is Auto.
LightSampling resolve_light_sampling(LightSampling s, float area, const Vec3& centre, const Vec3& normal, const Vec3& x);

}  // namespace lancer
