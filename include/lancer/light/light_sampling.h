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

}  // namespace lancer
