// How a point on an area light is chosen, a setting every area light kind reads.
#pragma once

#include <cstdint>
#include <string>

namespace lancer {

/// How a point on an area light is chosen: uniformly by area, or uniformly in the solid angle
/// the light subtends (spherical rectangles, spherical triangles, the cone of a sphere; disks
/// always use area sampling).
enum class LightSampling : uint8_t { Area, SolidAngle };
bool parse_light_sampling(const std::string& name, LightSampling& s);
const char* light_sampling_name(LightSampling s);

}  // namespace lancer
