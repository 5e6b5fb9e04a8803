// Environment lights.
#include "lancer/light/environment_light.h"

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

// a direction's sin(theta) below which its density in uv is not turned into solid angle
constexpr float min_sin_theta = 1e-6f;

Vec3 to_environment(const EnvironmentLight& l, const Vec3& d) {
  // the inverse of the rotation by the angle about +y
  return Vec3(l.cos_rotation * d.x - l.sin_rotation * d.z, d.y, l.sin_rotation * d.x + l.cos_rotation * d.z);
}

Vec3 to_world(const EnvironmentLight& l, const Vec3& d) {
  return Vec3(l.cos_rotation * d.x + l.sin_rotation * d.z, d.y, -l.sin_rotation * d.x + l.cos_rotation * d.z);
}

const Rgb& texel(const EnvironmentImage& img, int x, int y) {
  x %= img.width;
  if (x < 0) x += img.width;
  return img.texels[size_t(std::clamp(y, 0, img.height - 1)) * size_t(img.width) + size_t(x)];
}

/// Bilinear lookup: columns at u = (i + 1/2) / width (periodic), rows at v = j / (height - 1).
Rgb lookup(const EnvironmentImage& img, const Vec2& uv) {
  const float x = uv.x * float(img.width) - 0.5f, y = uv.y * float(img.height - 1);
  const float fx = std::floor(x), fy = std::min(std::floor(y), float(img.height - 2));
  const float wx = x - fx, wy = std::clamp(y - fy, 0.0f, 1.0f);
  const int ix = int(fx), iy = int(fy);
  const Rgb top = (1.0f - wx) * texel(img, ix, iy) + wx * texel(img, ix + 1, iy);
  const Rgb bottom = (1.0f - wx) * texel(img, ix, iy + 1) + wx * texel(img, ix + 1, iy + 1);
  return (1.0f - wy) * top + wy * bottom;
}

/// The sampling distribution's cell grid runs from u = 1/(2 width) (the first column's centre)
/// and wraps; its coordinate s = u - 1/(2 width) mod 1.
float cell_coordinate(const EnvironmentImage& img, float u) {
  float s = u - 0.5f / float(img.width);
  s -= std::floor(s);
  return std::min(s, 0x1.fffffep-1f);
}

}  // namespace

Vec2 environment_uv(const Vec3& d) {
  float u = std::atan2(d.x, -d.z) * (0.5f * inv_pi);
  if (u < 0.0f) u += 1.0f;
  return Vec2(std::min(u, 0x1.fffffep-1f), std::acos(std::clamp(d.y, -1.0f, 1.0f)) * inv_pi);
}

Vec3 environment_direction(const Vec2& uv) {
  const float phi = 2.0f * pi * uv.x, theta = pi * uv.y;
  const float s = std::sin(theta);
  return Vec3(std::sin(phi) * s, std::cos(theta), -std::cos(phi) * s);
}

std::shared_ptr<const EnvironmentImage> make_environment_image(int width, int height, std::vector<Rgb> texels) {
  auto img = std::make_shared<EnvironmentImage>();
  img->width = width;
  img->height = height;
  img->texels = std::move(texels);
  // cell (i, j) lies between texel columns i, i + 1 and rows j, j + 1: its weight is the mean
  // luminance of its corners (positive wherever the interpolated radiance can be) times the
  // solid angle of its band
  const int rows = height - 1;
  std::vector<float> weights(size_t(width) * size_t(rows));
  for (int j = 0; j < rows; ++j) {
    const float band = std::cos(pi * float(j) / float(rows)) - std::cos(pi * float(j + 1) / float(rows));
    for (int i = 0; i < width; ++i) {
      const float lum = 0.25f * (luminance(texel(*img, i, j)) + luminance(texel(*img, i + 1, j)) + luminance(texel(*img, i, j + 1)) +
                                 luminance(texel(*img, i + 1, j + 1)));
      weights[size_t(j) * size_t(width) + size_t(i)] = std::max(0.0f, lum) * band;
    }
  }
  img->distribution = Distribution2D(weights, size_t(width), size_t(rows));
  return img;
}

Rgb environment_radiance(const EnvironmentLight& l, const Vec3& d) {
  if (!l.image) return l.radiance;
  return l.radiance * lookup(*l.image, environment_uv(to_environment(l, d)));
}

LightSample sample(const EnvironmentLight& l, const Vec2& u) {
  LightSample s;
  Vec3 d_env;
  if (!l.image || !(l.image->distribution.integral() > 0.0)) {
    // uniform over the sphere
    const float z = 1.0f - 2.0f * u.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.0f * pi * u.y;
    d_env = Vec3(r * std::cos(phi), r * std::sin(phi), z);
    s.pdf = 0.25f * inv_pi;
  } else {
    const EnvironmentImage& img = *l.image;
    float pdf_cells = 0.0f;
    const Vec2 c = img.distribution.sample(u, pdf_cells);
    float su = c.x + 0.5f / float(img.width);
    if (su >= 1.0f) su -= 1.0f;
    const Vec2 uv(su, c.y);
    d_env = environment_direction(uv);
    const float sin_theta = std::sin(pi * uv.y);
    if (!(pdf_cells > 0.0f) || sin_theta < min_sin_theta) return LightSample{};
    s.pdf = pdf_cells / (2.0f * pi * pi * sin_theta);
  }
  s.wi = to_world(l, d_env);
  s.radiance = environment_radiance(l, s.wi);
  s.infinite = true;
  return s;
}

float pdf_direction(const EnvironmentLight& l, const Vec3& d) {
  if (!l.image || !(l.image->distribution.integral() > 0.0)) return 0.25f * inv_pi;
  const EnvironmentImage& img = *l.image;
  const Vec3 d_env = to_environment(l, d);
  const float sin_theta = std::sqrt(std::max(0.0f, d_env.x * d_env.x + d_env.z * d_env.z));
  if (sin_theta < min_sin_theta) return 0.0f;
  const Vec2 uv = environment_uv(d_env);
  return img.distribution.pdf(Vec2(cell_coordinate(img, uv.x), uv.y)) / (2.0f * pi * pi * sin_theta);
}

float power(const EnvironmentLight& l) {
  float mean = luminance(l.radiance);
  if (l.image) {
    // the distribution's integral is the mean over cells of luminance x band (a cell's solid
    // angle times width / 2 pi): the sphere's mean radiance is integral (height - 1) / 2
    mean *= float(l.image->distribution.integral() * double(l.image->height - 1) / 2.0);
  }
  return pi * l.scene_radius * l.scene_radius * 4.0f * pi * mean;
}

}  // namespace lancer
