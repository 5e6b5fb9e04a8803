// The chi-square harness on samplers whose densities are known in closed form: correct ones
// pass, and each kind of wrong density, pdf, weight or failure rate is rejected.
#include "support/chi2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace lancer::test {
namespace {

constexpr double inv_four_pi = 1.0 / (4.0 * M_PI);

Vec3 uniform_sphere(const Vec2& u) {
  const float z = 1.0f - 2.0f * u.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.0f * pi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

/// Malley's method: a uniform disk point lifted to the hemisphere, density cos(theta) / pi.
Vec3 cosine_hemisphere(const Vec2& u) {
  const float r = std::sqrt(u.x), phi = 2.0f * pi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u.x)));
}

double cosine_density(const DVec3& w) { return w.z > 0.0 ? w.z / M_PI : 0.0; }

DirectionSampler cosine_sampler() {
  return [](const Vec2& u, float) -> std::optional<DirectionSample> {
    const Vec3 w = cosine_hemisphere(u);
    if (w.z <= 0.0f) return std::nullopt;
    // a white Lambertian BRDF: f cos / pdf = 1
    return DirectionSample{w, w.z / M_PI, 1.0};
  };
}

Chi2Result run(const std::string& name, const SphericalGrid& grid, const DirectionSampler& s, const DirectionFunction& pdf,
               Chi2Options o = {}) {
  o.name = name;
  if (o.samples == Chi2Options{}.samples) o.samples = 100000;
  const Chi2Result r = chi2_direction_test(grid, s, pdf, o);
  std::printf("%s\n", r.summary.c_str());
  return r;
}

TEST(Chi2Harness, UniformSpherePasses) {
  Chi2Options o;
  o.total_probability = 1.0;
  const Chi2Result r = run(
      "uniform-sphere", SphericalGrid::uniform(10, 20),
      [](const Vec2& u, float) { return std::optional<DirectionSample>(DirectionSample{uniform_sphere(u), inv_four_pi}); },
      [](const DVec3&) { return inv_four_pi; }, o);
  EXPECT_TRUE(r.passed()) << r.report;
  EXPECT_EQ(r.dof, 199);
  EXPECT_NEAR(r.integral, 1.0, 1e-12);
}

TEST(Chi2Harness, CosineHemispherePassesWithItsWeights) {
  Chi2Options o;
  o.total_probability = 1.0;
  o.value = [](const DVec3& w) { return cosine_density(w); };  // f cos = cos / pi
  const Chi2Result r = run("cosine-hemisphere", SphericalGrid::uniform(10, 20), cosine_sampler(), cosine_density, o);
  EXPECT_TRUE(r.passed()) << r.report;
  EXPECT_EQ(r.weight_mismatches, 0u);
}

TEST(Chi2Harness, NarrowTiltedLobePassesOnACapGrid) {
  // a power-cosine lobe (n = 2000) about a tilted axis, sampled exactly; the cap grid's axis is
  // 0.01 rad away from the lobe's so that the peak is not on a pole
  const double n = 2000.0;
  const DVec3 lobe = glm::normalize(DVec3(0.3, -0.2, 1.0));
  DVec3 t = glm::normalize(glm::cross(lobe, DVec3(1, 0, 0))), b = glm::cross(lobe, t);
  auto sampler = [&](const Vec2& u, float) -> std::optional<DirectionSample> {
    const double c = std::pow(double(u.x), 1.0 / (n + 1.0)), s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const double phi = 2.0 * M_PI * u.y;
    const DVec3 w = s * std::cos(phi) * t + s * std::sin(phi) * b + c * lobe;
    return DirectionSample{Vec3(w), (n + 1.0) / (2.0 * M_PI) * std::pow(glm::dot(glm::normalize(DVec3(Vec3(w))), lobe), n)};
  };
  auto density = [&](const DVec3& w) {
    const double c = glm::dot(w, lobe);
    return c > 0.0 ? (n + 1.0) / (2.0 * M_PI) * std::pow(c, n) : 0.0;
  };
  Chi2Options o;
  o.total_probability = 1.0;
  o.pdf_tolerance = 2e-3;  // a float direction 1e-7 off the double one moves cos^2000 by ~1e-4 relative
  const Chi2Result r = run("cos2000-lobe", SphericalGrid::cap(glm::normalize(lobe + DVec3(0.01, 0, 0)), 0.15, 12, 4, 24), sampler,
                           density, o);
  EXPECT_TRUE(r.passed()) << r.report;
}

TEST(Chi2Harness, CosineSamplesAgainstAUniformHemisphereDensityFail) {
  const Chi2Result r = run("cosine-vs-uniform", SphericalGrid::uniform(10, 20), cosine_sampler(),
                           [](const DVec3& w) { return w.z > 0.0 ? 0.5 / M_PI : 0.0; });
  EXPECT_FALSE(r.passed());
  EXPECT_LT(r.p_value, 1e-30);
  EXPECT_GT(r.pdf_mismatches, 0u);  // the reported pdf (cos / pi) is not the density either
}

TEST(Chi2Harness, DensityOnePercentLowOverAHalfFails) {
  // one half of the hemisphere 1 % low, the other 1 % high: still normalised, so only the
  // histogram can tell. The non-centrality is N x 1e-4 (100 at 1e6 samples) whatever the grid,
  // against a chi-square spread of sqrt(2 dof): so a coarse grid (4 x 4, 8 cells with mass);
  // a 200-cell grid at 2e5 samples does not see a 1 % error
  Chi2Options o;
  o.samples = 1000000;
  o.pdf_tolerance = 0.05;
  o.total_probability = 1.0;
  const Chi2Result r = run("cosine-1pct-skewed", SphericalGrid::uniform(4, 4), cosine_sampler(),
                           [](const DVec3& w) { return cosine_density(w) * (w.y >= 0.0 ? 0.99 : 1.01); }, o);
  EXPECT_FALSE(r.passed());
  EXPECT_LT(r.p_value, 1e-8) << r.report;
  EXPECT_NEAR(r.integral, 1.0, 1e-6);
}

TEST(Chi2Harness, DensityOnePercentLowInAQuadrantFails) {
  // not normalised: the integral (0.9975) and the sampler-failure category both show it
  Chi2Options o;
  o.pdf_tolerance = 0.05;
  const Chi2Result r = run("cosine-1pct-low", SphericalGrid::uniform(10, 20), cosine_sampler(),
                           [](const DVec3& w) { return cosine_density(w) * (w.x >= 0.0 && w.y >= 0.0 ? 0.99 : 1.0); }, o);
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.integral, 0.9975, 1e-5);
  o.total_probability = 1.0;
  const Chi2Result known = run("cosine-1pct-low-known", SphericalGrid::uniform(10, 20), cosine_sampler(),
                               [](const DVec3& w) { return cosine_density(w) * (w.x >= 0.0 && w.y >= 0.0 ? 0.99 : 1.0); }, o);
  EXPECT_NE(known.report.find("integrates to 0.997"), std::string::npos) << known.report;
}

TEST(Chi2Harness, WrongReportedPdfOrWeightFails) {
  auto pdf_too_high = [](const Vec2& u, float) -> std::optional<DirectionSample> {
    const Vec3 w = cosine_hemisphere(u);
    return DirectionSample{w, 1.01 * w.z / M_PI, 1.0};
  };
  Chi2Options o;
  o.value = [](const DVec3& w) { return cosine_density(w); };
  const Chi2Result r = run("cosine-pdf-1pct-high", SphericalGrid::uniform(10, 20), pdf_too_high, cosine_density, o);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.pdf_mismatches, r.accepted);
  EXPECT_TRUE(r.p_value >= r.threshold);  // the directions themselves are right
  o.value = [](const DVec3& w) { return 0.9 * cosine_density(w); };  // albedo 0.9 but weight 1
  const Chi2Result s = run("cosine-weight-wrong", SphericalGrid::uniform(10, 20), cosine_sampler(), cosine_density, o);
  EXPECT_FALSE(s.passed());
  EXPECT_EQ(s.weight_mismatches, s.accepted);
}

TEST(Chi2Harness, FailuresCountAgainstTheDensitysIntegral) {
  // a uniform sphere sampler that gives up when u1 < 0.3: correct for density 0.7 / (4 pi)
  auto sometimes = [](const Vec2& u, float u1) -> std::optional<DirectionSample> {
    if (u1 < 0.3f) return std::nullopt;
    return DirectionSample{uniform_sphere(u), 0.7 * inv_four_pi};
  };
  Chi2Options o;
  o.pdf_tolerance = 0.5;
  const Chi2Result good = run("uniform-70pct", SphericalGrid::uniform(10, 20), sometimes, [](const DVec3&) { return 0.7 * inv_four_pi; }, o);
  EXPECT_TRUE(good.passed()) << good.report;
  EXPECT_NEAR(double(good.accepted) / double(good.samples), 0.7, 0.005);
  // the same samples claimed to be a full density: 30 % are missing
  const Chi2Result bad = run("uniform-70pct-claimed-full", SphericalGrid::uniform(10, 20), sometimes, [](const DVec3&) { return inv_four_pi; }, o);
  EXPECT_FALSE(bad.passed());
  EXPECT_LT(bad.p_value, 1e-30);
}

TEST(Chi2Harness, SamplesWhereTheDensityIsZeroFail) {
  // 1 % of the directions mirrored into the lower hemisphere, where the density is 0
  auto leaky = [](const Vec2& u, float u1) -> std::optional<DirectionSample> {
    Vec3 w = cosine_hemisphere(u);
    if (u1 < 0.01f) w.z = -w.z;
    return DirectionSample{w, std::abs(w.z) / M_PI};
  };
  Chi2Options o;
  o.max_mismatch_fraction = 1.0;
  const Chi2Result r = run("cosine-leaky", SphericalGrid::uniform(10, 20), leaky, cosine_density, o);
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.stray, 0.01 * double(r.samples), 0.002 * double(r.samples));
  EXPECT_EQ(double(r.edge_misses), r.stray);
  EXPECT_NE(r.report.find("integrates to 0"), std::string::npos) << r.report;
}

}  // namespace
}  // namespace lancer::test
