// Delta-light sampling: inverse-square law, the glTF spot falloff, directional irradiance.
#include "lancer/scene/light.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

TEST(Light, PointIrradianceFallsOffWithDistanceSquared) {
  RenderLight l;
  l.position = Vec3(0, 2, 0);
  l.intensity = Rgb(8.0f);
  const LightSample s = sample_light(l, Vec3(0, 0, 0));
  EXPECT_FLOAT_EQ(s.irradiance.r, 2.0f);
  EXPECT_EQ(s.wi, Vec3(0, 1, 0));
  EXPECT_FALSE(s.at_infinity);
  EXPECT_EQ(sample_light(l, Vec3(0, 2, 0)).irradiance, Rgb(0.0f));  // a point on the light: no direction
}

TEST(Light, SpotFalloffMatchesTheGltfFormula) {
  const float inner = std::cos(0.3f), outer = std::cos(0.6f);
  RenderLight l;
  l.kind = LightKind::Spot;
  l.position = Vec3(0, 1, 0);
  l.direction = Vec3(0, -1, 0);
  l.intensity = Rgb(1.0f);
  l.cos_inner = inner;
  l.cos_outer = outer;
  for (float angle = 0.0f; angle < 1.2f; angle += 0.01f) {
    const Vec3 p(std::tan(angle), 0.0f, 0.0f);
    const float d2 = glm::dot(p - l.position, p - l.position);
    const float x = std::clamp((std::cos(angle) - outer) / (inner - outer), 0.0f, 1.0f);
    EXPECT_NEAR(sample_light(l, p).irradiance.g * d2, x * x, 1e-5f) << angle;
  }
  EXPECT_FLOAT_EQ(spot_falloff(1.0f, inner, outer), 1.0f);
  EXPECT_FLOAT_EQ(spot_falloff(outer, inner, outer), 0.0f);
}

TEST(Light, DirectionalGivesConstantIrradianceFromInfinity) {
  RenderLight l;
  l.kind = LightKind::Directional;
  l.direction = glm::normalize(Vec3(1, -1, 0));
  l.intensity = Rgb(0.5f);
  const LightSample s = sample_light(l, Vec3(100, -3, 7));
  EXPECT_TRUE(s.at_infinity);
  EXPECT_EQ(s.irradiance, Rgb(0.5f));
  EXPECT_NEAR(glm::length(s.wi + l.direction), 0.0f, 1e-7f);
}

}  // namespace
}  // namespace lancer
