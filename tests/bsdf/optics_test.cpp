// Reflection, refraction (Snell, total internal reflection) and Fresnel against their formulas.
#include "lancer/core/hash.h"
#include "lancer/bsdf/optics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

Vec3 random_unit_upper(uint32_t i) {
  const float u = unit_float(hash_combine(1, i)), v = unit_float(hash_combine(2, i));
  const float z = u, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.0f * pi * v;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

TEST(Optics, ReflectionIsTheMirrorImageAboutTheNormal) {
  // the law of reflection, from its geometric properties (not the formula the code uses): the
  // same angle to n, in the plane of incidence, on the other side of n; reflecting twice is the
  // identity, and a tilted normal gives the rotated answer (invariance)
  const Vec3 n(0, 0, 1);
  for (uint32_t i = 0; i < 1000; ++i) {
    const Vec3 v = random_unit_upper(i);
    const Vec3 r = reflect(v, n);
    EXPECT_NEAR(glm::length(r), 1.0f, 1e-6f);
    EXPECT_NEAR(r.z, v.z, 1e-6f);                                 // angle of reflection = angle of incidence
    EXPECT_NEAR(glm::dot(glm::cross(v, n), r), 0.0f, 1e-6f);     // in the plane of incidence
    EXPECT_NEAR(r.x, -v.x, 1e-6f);                                // the tangential part reversed
    EXPECT_NEAR(r.y, -v.y, 1e-6f);
    EXPECT_NEAR(glm::length(reflect(r, n) - v), 0.0f, 2e-6f);    // an involution
    // rotate the whole configuration: reflect commutes with rotations
    const Vec3 axis = glm::normalize(Vec3(0.3f, -0.7f, 0.2f + 0.001f * float(i)));
    const float a = 0.001f * float(i);
    auto rot = [&](const Vec3& w) {
      return w * std::cos(a) + glm::cross(axis, w) * std::sin(a) + axis * glm::dot(axis, w) * (1.0f - std::cos(a));
    };
    EXPECT_NEAR(glm::length(reflect(rot(v), rot(n)) - rot(r)), 0.0f, 5e-6f);
  }
}

TEST(Optics, SnellsLawHoldsOverRandomDirections) {
  const Vec3 n(0, 0, 1);
  const float pairs[][2] = {{1.0f, 1.5f}, {1.5f, 1.0f}, {1.0f, 2.4f}, {1.33f, 1.5f}};
  int refracted = 0;
  for (const auto& p : pairs) {
    for (uint32_t i = 0; i < 5000; ++i) {
      const Vec3 v = random_unit_upper(i);
      Vec3 t;
      float cos_t;
      const float cos_i = v.z, sin_i = std::sqrt(std::max(0.0f, 1.0f - cos_i * cos_i));
      const float eta = p[0] / p[1];
      const bool ok = refract(v, n, eta, t, cos_t);
      const float k = 1.0f - eta * eta * (1.0f - cos_i * cos_i);
      ASSERT_EQ(ok, k >= 0.0f);
      if (!ok) continue;
      ++refracted;
      EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
      EXPECT_LT(t.z, 0.0f + 1e-7f);  // leaves on the other side
      const float sin_t = std::sqrt(t.x * t.x + t.y * t.y);
      EXPECT_NEAR(p[0] * sin_i, p[1] * sin_t, 1e-6f);
      EXPECT_NEAR(-t.z, cos_t, 1e-6f);
      // the refracted ray stays in the plane of incidence
      EXPECT_NEAR(glm::dot(glm::cross(v, n), t), 0.0f, 1e-6f);
    }
  }
  EXPECT_GT(refracted, 10000);
}

TEST(Optics, TotalInternalReflectionExactlyPastCriticalAngle) {
  const Vec3 n(0, 0, 1);
  const double critical = std::asin(1.0 / 1.5);
  Vec3 t;
  float cos_t;
  for (double delta : {1e-3, 1e-4}) {
    const double below = critical - delta, above = critical + delta;
    const Vec3 v_below(float(std::sin(below)), 0.0f, float(std::cos(below)));
    const Vec3 v_above(float(std::sin(above)), 0.0f, float(std::cos(above)));
    EXPECT_TRUE(refract(v_below, n, 1.5f, t, cos_t)) << delta;
    EXPECT_FALSE(refract(v_above, n, 1.5f, t, cos_t)) << delta;
    EXPECT_EQ(fresnel_dielectric(float(std::cos(above)), 1.5f, 1.0f), 1.0f);
    EXPECT_LT(fresnel_dielectric(float(std::cos(below)), 1.5f, 1.0f), 1.0f);
  }
}

TEST(Optics, FresnelNormalIncidenceGrazingAndComplement) {
  for (float n2 : {1.33f, 1.5f, 2.4f}) {
    const float expected = ((1.0f - n2) / (1.0f + n2)) * ((1.0f - n2) / (1.0f + n2));
    EXPECT_NEAR(fresnel_dielectric(1.0f, 1.0f, n2), expected, 1e-7f);
    EXPECT_NEAR(fresnel_dielectric(1.0f, n2, 1.0f), expected, 1e-7f);  // symmetric at normal incidence
    EXPECT_NEAR(fresnel_dielectric(0.0f, 1.0f, n2), 1.0f, 1e-6f);     // grazing
    EXPECT_NEAR(fresnel_dielectric(1e-4f, 1.0f, n2), 1.0f, 1e-3f);
  }
  // energy conservation, R + T = 1, with T computed independently from the amplitude
  // transmission coefficients (Born & Wolf): T = (n2 cos_t / n1 cos_i) (|t_s|^2 + |t_p|^2) / 2;
  // and reciprocity: R(θi, n1->n2) equals R(θt, n2->n1)
  for (int i = 1; i <= 100; ++i) {
    const float cos_i = float(i) / 100.0f;
    const float r = fresnel_dielectric(cos_i, 1.0f, 1.5f);
    EXPECT_GE(r, 0.0f);
    EXPECT_LE(r, 1.0f);
    const double ci = cos_i, n1 = 1.0, n2 = 1.5, st = std::sqrt(1.0 - ci * ci) * n1 / n2, ct = std::sqrt(1.0 - st * st);
    const double ts = 2.0 * n1 * ci / (n1 * ci + n2 * ct), tp = 2.0 * n1 * ci / (n2 * ci + n1 * ct);
    const double t = (n2 * ct) / (n1 * ci) * 0.5 * (ts * ts + tp * tp);
    EXPECT_NEAR(r + t, 1.0, 2e-6) << cos_i;
    const float sin_t = std::sqrt(1.0f - cos_i * cos_i) / 1.5f;
    const float cos_t = std::sqrt(1.0f - sin_t * sin_t);
    // float round trip through cos_t is ill-conditioned near grazing incidence
    EXPECT_NEAR(fresnel_dielectric(cos_t, 1.5f, 1.0f), r, cos_i < 0.1f ? 5e-5f : 5e-6f);
  }
}

TEST(Optics, SchlickMatchesF0AndGrazing) {
  const Rgb f0(0.9f, 0.6f, 0.3f);
  EXPECT_NEAR(glm::length(fresnel_schlick(f0, 1.0f) - f0), 0.0f, 1e-7f);
  EXPECT_NEAR(glm::length(fresnel_schlick(f0, 0.0f) - Rgb(1.0f)), 0.0f, 1e-7f);
}

}  // namespace
}  // namespace lancer
