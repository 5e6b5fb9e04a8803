// Delta lights against their definitions: the inverse-square law, the glTF spot falloff and the
// KHR_lights_punctual range window written out here, directional irradiance from infinity.
#include "lancer/light/light.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

TEST(PointLight, IrradianceFallsOffWithDistanceSquared) {
  const RenderLight l = PointLight{Vec3(0, 2, 0), Rgb(8.0f)};
  const LightSample s = sample_light(l, {}, Vec3(0, 0, 0), Vec2(0.5f), 0.5f, LightSampling::Area);
  EXPECT_FLOAT_EQ(s.radiance.r, 2.0f);
  EXPECT_EQ(s.wi, Vec3(0, 1, 0));
  EXPECT_TRUE(s.delta);
  EXPECT_FALSE(s.infinite);
  EXPECT_FLOAT_EQ(s.distance, 2.0f);
  EXPECT_FALSE(sample_light(l, {}, Vec3(0, 2, 0), Vec2(0.5f), 0.5f, LightSampling::Area));  // on the light: no direction
}

TEST(PointLight, RangeWindowIsTheKhrLightsPunctualOne) {
  // the extension's recommendation: attenuation = clamp(1 - (d / range)^4, 0, 1) / d^2
  for (float d : {0.1f, 1.0f, 2.0f, 3.0f, 3.9f, 4.0f, 5.0f}) {
    const float expected = std::clamp(1.0f - std::pow(d / 4.0f, 4.0f), 0.0f, 1.0f);
    EXPECT_NEAR(range_window(d, 4.0f), expected, 1e-6f) << d;
    const LightSample s = sample(PointLight{Vec3(0, d, 0), Rgb(1.0f), 4.0f}, Vec3(0.0f));
    EXPECT_NEAR(s.radiance.r * d * d, expected, 1e-5f) << d;
  }
  EXPECT_EQ(range_window(1e6f, 0.0f), 1.0f);  // range 0: unlimited
}

TEST(SpotLight, FalloffMatchesTheGltfFormula) {
  const float inner = std::cos(0.3f), outer = std::cos(0.6f);
  SpotLight l;
  l.position = Vec3(0, 1, 0);
  l.direction = Vec3(0, -1, 0);
  l.intensity = Rgb(1.0f);
  l.cos_inner = inner;
  l.cos_outer = outer;
  for (float angle = 0.0f; angle < 1.2f; angle += 0.01f) {
    const Vec3 p(std::tan(angle), 0.0f, 0.0f);
    const float d2 = glm::dot(p - l.position, p - l.position);
    const float x = std::clamp((std::cos(angle) - outer) / (inner - outer), 0.0f, 1.0f);
    EXPECT_NEAR(sample(l, p).radiance.g * d2, x * x, 1e-5f) << angle;
  }
  EXPECT_FLOAT_EQ(spot_falloff(1.0f, inner, outer), 1.0f);
  EXPECT_FLOAT_EQ(spot_falloff(outer, inner, outer), 0.0f);
}

TEST(DirectionalLight, ConstantIrradianceFromInfinity) {
  const Vec3 dir = glm::normalize(Vec3(1, -1, 0));
  const LightSample s = sample(DirectionalLight{dir, Rgb(0.5f)}, Vec3(100, -3, 7));
  EXPECT_TRUE(s.infinite);
  EXPECT_TRUE(s.delta);
  EXPECT_EQ(s.radiance, Rgb(0.5f));
  EXPECT_NEAR(glm::length(s.wi + dir), 0.0f, 1e-7f);
}

}  // namespace
}  // namespace lancer
