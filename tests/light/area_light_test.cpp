// Area-light sampling against references lancer does not compute: numerical quadrature of the
// irradiance over rectangles and triangles, pi L sin^2(alpha) cos(theta) for spheres; both
// strategies (and auto, which picks one per shading point) unbiased, and solid-angle sampling has
// lower error for near, large lights.
#include "lancer/core/hash.h"
#include "lancer/light/auto_light_sampling.h"
#include "lancer/light/light.h"
#include "lancer/render/sampler.h"
#include "support/irradiance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace lancer {
namespace {

RenderLight rectangle(const Vec3& corner, const Vec3& eu, const Vec3& ev, float L) {
  RectangleLight e;
  e.corner = corner;
  e.edge_u = eu;
  e.edge_v = ev;
  e.emission.radiance = Rgb(L);
  prepare(e);
  return e;
}

RenderLight triangles(const std::vector<Vec3>& p, float L) {
  TriangleMeshLight e;
  for (size_t i = 0; i + 2 < p.size(); i += 3) {
    EmitterTriangle t{p[i], p[i + 1], p[i + 2]};
    t.n = glm::normalize(glm::cross(p[i + 1] - p[i], p[i + 2] - p[i]));
    e.triangles.push_back(t);
  }
  e.emission.radiance = Rgb(L);
  prepare(e);
  return e;
}

RenderLight sphere(const Vec3& c, float r, float L) {
  SphereLight e;
  e.center = c;
  e.radius = r;
  e.emission.radiance = Rgb(L);
  prepare(e);
  return e;
}

/// E estimate at x (normal n) from n_samples stratified samples of pattern `seed`.
double estimate(const RenderLight& e, const Vec3& x, const Vec3& n, uint32_t n_samples, LightSampling s, uint32_t seed) {
  const std::vector<Texture> none;
  double sum = 0.0;
  for (uint32_t j = 0; j < n_samples; ++j) {
    const Vec2 u = cmj_2d(j, n_samples, seed);
    const float pick = unit_float(hash_combine(seed, j));
    const LightSample ls = sample_light(e, none, x, u, pick, s);
    if (!ls) continue;
    const double cos_s = glm::dot(n, ls.wi);
    if (cos_s > 0.0) sum += double(ls.radiance.r) * cos_s / double(ls.pdf);
  }
  return sum / n_samples;
}

struct Placement {
  const char* name;
  Vec3 x, n;
};

// a 1 x 1 rectangle at y = 1 facing down, centred on the origin
const Vec3 corner(-0.5f, 1.0f, -0.5f), eu(1.0f, 0.0f, 0.0f), ev(0.0f, 0.0f, 1.0f);
const Placement placements[] = {
    {"near", Vec3(0.1f, 0.9f, 0.05f), Vec3(0, 1, 0)},
    {"far", Vec3(0.3f, -20.0f, 0.2f), Vec3(0, 1, 0)},
    {"grazing", Vec3(3.0f, 0.8f, 0.0f), glm::normalize(Vec3(-0.05f, 1.0f, 0.0f))},
};

std::vector<DVec3> rect_polygon() {
  return {DVec3(corner), DVec3(corner + eu), DVec3(corner + eu + ev), DVec3(corner + ev)};
}
const DVec3 down(0, -1, 0);

TEST(AreaLight, RectangleIrradianceMatchesLambertPolygonFormula) {
  const RenderLight e = rectangle(corner, eu, ev, 3.0f);
  ASSERT_LT(std::get<RectangleLight>(e).normal.y, 0.0f);  // faces down
  for (const Placement& p : placements) {
    const double exact = test::polygon_irradiance_quadrature(rect_polygon(), down, DVec3(p.x), DVec3(p.n), 3.0);
    for (LightSampling s : {LightSampling::Area, LightSampling::SolidAngle}) {
      const double est = estimate(e, p.x, p.n, 1 << 16, s, 7);
      EXPECT_NEAR(est / exact, 1.0, 0.005) << p.name << " " << light_sampling_name(s);
    }
  }
}

TEST(AreaLight, TriangleIrradianceMatchesLambertPolygonFormula) {
  const Vec3 a(-0.6f, 1.0f, -0.4f), b(0.5f, 1.0f, -0.5f), c(0.0f, 1.0f, 0.7f);  // counter-clockwise seen from below: faces down
  const RenderLight e = triangles({a, b, c}, 2.0f);
  const std::vector<DVec3> poly = {DVec3(a), DVec3(b), DVec3(c)};
  for (const Placement& p : placements) {
    const double exact = test::polygon_irradiance_quadrature(poly, down, DVec3(p.x), DVec3(p.n), 2.0);
    for (LightSampling s : {LightSampling::Area, LightSampling::SolidAngle}) {
      const double est = estimate(e, p.x, p.n, 1 << 16, s, 11);
      EXPECT_NEAR(est / exact, 1.0, 0.005) << p.name << " " << light_sampling_name(s);
    }
  }
}

TEST(AreaLight, SphereIrradianceMatchesClosedForm) {
  const RenderLight e = sphere(Vec3(0.3f, 2.0f, -0.2f), 0.5f, 5.0f);
  for (const Vec3 n : {Vec3(0, 1, 0), glm::normalize(Vec3(0.3f, 1.0f, 0.2f))}) {
    const DVec3 to_c = DVec3(std::get<SphereLight>(e).center);
    const double d = glm::length(to_c), cos_theta = glm::dot(DVec3(n), to_c / d);
    const double exact = test::sphere_irradiance(5.0, 0.5, d, cos_theta);
    for (LightSampling s : {LightSampling::Area, LightSampling::SolidAngle}) {
      EXPECT_NEAR(estimate(e, Vec3(0.0f), n, 1 << 16, s, 3) / exact, 1.0, 0.005) << light_sampling_name(s);
    }
  }
}

/// The same estimate with the renderer's Sampler (one pixel sample holding n light samples).
double estimate_with(const RenderLight& e, const Vec3& x, const Vec3& n, uint32_t n_samples, LightSampling s, SamplerKind kind,
                     uint32_t seed) {
  const std::vector<Texture> none;
  Sampler sampler(kind, 1, seed);
  sampler.start(0, 0, 0);
  const uint32_t dim = sampler.next_dimension();
  double sum = 0.0;
  for (uint32_t j = 0; j < n_samples; ++j) {
    const LightSample ls = sample_light(e, none, x, sampler.get_2d_at(dim, j, n_samples), 0.5f, s);
    if (!ls) continue;
    const double cos_s = glm::dot(n, ls.wi);
    if (cos_s > 0.0) sum += double(ls.radiance.r) * cos_s / double(ls.pdf);
  }
  return sum / n_samples;
}

// RMSE of the estimate over many independent trials (seeds), their mean and its standard error
void error_of(const RenderLight& e, const Placement& p, double exact, LightSampling s, SamplerKind kind, uint32_t n,
              double& rmse, double& mean, double& std_error) {
  const int trials = 2000;
  double sq = 0.0, sum = 0.0, sum2 = 0.0;
  for (int t = 0; t < trials; ++t) {
    const double v = estimate_with(e, p.x, p.n, n, s, kind, hash_combine(uint32_t(t), n));
    sq += (v - exact) * (v - exact);
    sum += v;
    sum2 += v * v;
  }
  mean = sum / trials;
  rmse = std::sqrt(sq / trials);
  std_error = std::sqrt(std::max(0.0, sum2 / trials - mean * mean) / trials);
}

TEST(AreaLight, BothStrategiesUnbiasedAndSolidAngleBetterForNearLights) {
  // a large light close to the receiver
  const RenderLight e = rectangle(Vec3(-1.0f, 0.4f, -1.0f), Vec3(2, 0, 0), Vec3(0, 0, 2), 1.0f);
  const Placement p{"near-large", Vec3(0.2f, 0.0f, 0.1f), Vec3(0, 1, 0)};
  const std::vector<DVec3> poly = {DVec3(-1, 0.4, -1), DVec3(-1, 0.4, 1), DVec3(1, 0.4, 1), DVec3(1, 0.4, -1)};
  const double exact = test::polygon_irradiance_quadrature(poly, down, DVec3(p.x), DVec3(p.n), 1.0);
  std::printf("relative RMSE of E, near large rectangle (2 x 2 at height 0.4), 2000 trials\n");
  std::printf("  sampler      strategy       1 sample   4 samples  16 samples  64 samples\n");
  for (SamplerKind kind : {SamplerKind::Independent, SamplerKind::Stratified, SamplerKind::Regular, SamplerKind::Sobol, SamplerKind::ZSobol}) {
    for (LightSampling s : {LightSampling::Area, LightSampling::SolidAngle}) {
      std::printf("  %-12s %-12s", sampler_name(kind), light_sampling_name(s));
      for (uint32_t n : {1u, 4u, 16u, 64u}) {
        double rmse, mean, se;
        error_of(e, p, exact, s, kind, n, rmse, mean, se);
        std::printf("  %10.5f", rmse / exact);
        // the regular grid is a deterministic quadrature, not a random estimator: table only
        if (kind == SamplerKind::Regular) continue;
        EXPECT_NEAR(mean, exact, 5.0 * se + 1e-6 * exact) << n;  // unbiased
        double rmse_area, m2, se2;
        if (s == LightSampling::SolidAngle) {
          error_of(e, p, exact, LightSampling::Area, kind, n, rmse_area, m2, se2);
          EXPECT_LT(rmse, rmse_area) << sampler_name(kind) << " " << n;
        }
      }
      std::printf("\n");
    }
  }
}

TEST(AreaLight, AutoStrategyIsUnbiasedAndChoosesByHowMuchTheJacobianVaries) {
  // auto picks per shading point, from its position only: the estimate at each point is that of
  // one unbiased strategy, so it must match the polygon quadrature like both of them
  const RenderLight rect = rectangle(corner, eu, ev, 3.0f);
  const Vec3 a(-0.6f, 1.0f, -0.4f), b(0.5f, 1.0f, -0.5f), c(0.0f, 1.0f, 0.7f);
  const RenderLight tri = triangles({a, b, c}, 2.0f);
  const std::vector<DVec3> tri_poly = {DVec3(a), DVec3(b), DVec3(c)};
  for (const Placement& p : placements) {
    const double exact_rect = test::polygon_irradiance_quadrature(rect_polygon(), down, DVec3(p.x), DVec3(p.n), 3.0);
    EXPECT_NEAR(estimate(rect, p.x, p.n, 1 << 16, LightSampling::Auto, 7) / exact_rect, 1.0, 0.005) << p.name;
    const double exact_tri = test::polygon_irradiance_quadrature(tri_poly, down, DVec3(p.x), DVec3(p.n), 2.0);
    EXPECT_NEAR(estimate(tri, p.x, p.n, 1 << 16, LightSampling::Auto, 11) / exact_tri, 1.0, 0.005) << p.name;
  }
  // from 0.1 below the 1 x 1 light its Jacobian h / d^3 varies by (0.72 / 0.1)^3, from 20 away by
  // less than 1.01: solid angle there, area here
  const RectangleLight& r = std::get<RectangleLight>(rect);
  EXPECT_EQ(strategy_at(r, placements[0].x, LightSampling::Auto), LightSampling::SolidAngle);
  EXPECT_EQ(strategy_at(r, placements[1].x, LightSampling::Auto), LightSampling::Area);
  EXPECT_EQ(strategy_at(r, placements[0].x, LightSampling::Area), LightSampling::Area);
  // the threshold itself: solid angle from a Jacobian ratio (d_max / d_min)^3 of 3 on, area below.
  // 3 is a measured choice (docs/sampling.md "Auto's threshold"), not a closed form: this pins
  // the rule against change; the estimates above check that either choice is right
  for (const auto& [ratio, expected] : {std::pair{2.5f, LightSampling::Area}, std::pair{2.9f, LightSampling::Area},
                                        std::pair{3.1f, LightSampling::SolidAngle}, std::pair{8.0f, LightSampling::SolidAngle}}) {
    EXPECT_EQ(auto_light_sampling(1.0f, std::cbrt(ratio * ratio)), expected) << ratio;
  }
  const EmitterTriangle& t = std::get<TriangleMeshLight>(tri).triangles[0];
  EXPECT_EQ(strategy_at(t, placements[0].x, LightSampling::Auto), LightSampling::SolidAngle);
  EXPECT_EQ(strategy_at(t, placements[1].x, LightSampling::Auto), LightSampling::Area);
  // the density of a sampled point, asked again through light_pdf (what MIS does), is the one it
  // was sampled with: sample and pdf make the same choice at the same point
  const std::vector<Texture> none;
  for (const Placement& p : placements) {
    for (const RenderLight* e : {&rect, &tri}) {
      for (uint32_t j = 0; j < 64; ++j) {
        const LightSample ls = sample_light(*e, none, p.x, cmj_2d(j, 64, 5), unit_float(hash_combine(5, j)), LightSampling::Auto);
        if (!ls) continue;
        LightHit hit{ls.p, ls.n, 0};
        if (e == &tri) ASSERT_TRUE(std::get<TriangleMeshLight>(*e).triangles.size() == 1);
        EXPECT_NEAR(light_pdf(*e, p.x, hit, LightSampling::Auto) / ls.pdf, 1.0, 2e-3) << p.name << " " << j;
      }
    }
  }
}

}  // namespace
}  // namespace lancer
