// Light from infinitely far away in every direction: a constant radiance or an equirectangular
// image, in Mitsuba 3's envmap convention (+y up, u = atan2(d.x, -d.z) / 2 pi wrapped to [0, 1),
// v = acos(d.y) / pi, image row 0 at the zenith, the image centre towards +z; texels bilinearly
// interpolated with columns centred at u = (i + 1/2) / width and rows at v = j / (height - 1)),
// importance-sampled by luminance x sin(theta) over the image's cells.
#pragma once

#include "lancer/light/light_sample.h"
#include "lancer/light/piecewise_distribution.h"

#include <memory>
#include <vector>

namespace lancer {

/// An equirectangular radiance image (linear RGB, row 0 at the zenith) with its sampling
/// distribution over the width x (height - 1) cells between texel rows.
struct EnvironmentImage {
  int width = 0, height = 0;
  std::vector<Rgb> texels;
  Distribution2D distribution;
};

/// Builds the sampling distribution of an image (width >= 1, height >= 2).
std::shared_ptr<const EnvironmentImage> make_environment_image(int width, int height, std::vector<Rgb> texels);

struct EnvironmentLight {
  Rgb radiance{1.0f};  // constant radiance, or a factor on the image
  std::shared_ptr<const EnvironmentImage> image;  // null: constant
  float cos_rotation = 1.0f, sin_rotation = 0.0f; // rotation of the environment about +y
  float scene_radius = 1.0f;  // for its power, against the other lights
};

/// The radiance arriving from direction d (unit, pointing away from the scene).
Rgb environment_radiance(const EnvironmentLight& l, const Vec3& d);
LightSample sample(const EnvironmentLight& l, const Vec2& u);
float pdf_direction(const EnvironmentLight& l, const Vec3& d);
/// pi r^2 times the mean radiance over the sphere, 4 pi: the flux through the scene's disk.
float power(const EnvironmentLight& l);

/// uv of a direction in the environment's own frame, and the direction of a uv.
Vec2 environment_uv(const Vec3& d);
Vec3 environment_direction(const Vec2& uv);

}  // namespace lancer
