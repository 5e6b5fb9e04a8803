// GGX lobes: normalised distribution, bounded energy, reciprocity, and sampled directions that
// follow the pdf (chi-square test).
#include "lancer/core/hash.h"
#include "lancer/bsdf/microfacet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace lancer {
namespace {

Vec3 dir(float theta, float phi) {
  return Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
}

// f(wo, wi) of a white conductor (F = 1)
float brdf(const Vec3& wo, const Vec3& wi, float alpha) {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  const Vec3 h = glm::normalize(wo + wi);
  return ggx::d(h, alpha) * ggx::g2(wo, wi, alpha) / (4.0f * wo.z * wi.z);
}

// integral over the hemisphere of g(w) dw, midpoint rule in (cos theta, phi)
template <typename F>
double hemisphere_integral(const F& g, int n_theta = 400, int n_phi = 200) {
  double sum = 0.0;
  for (int i = 0; i < n_theta; ++i) {
    const double mu = (i + 0.5) / n_theta;
    const float theta = float(std::acos(mu));
    for (int j = 0; j < n_phi; ++j) sum += g(dir(theta, float(2.0 * M_PI * (j + 0.5) / n_phi)));
  }
  return sum * (1.0 / n_theta) * (2.0 * M_PI / n_phi);
}

TEST(Microfacet, DistributionIsNormalisedAndEnergyIsBounded) {
  for (float alpha : {0.1f, 0.2f, 0.5f, 1.0f}) {
    // projected-area normalisation: integral of D(h) cos(theta_h) dh = 1
    const int nt = alpha < 0.3f ? 3000 : 400;
    EXPECT_NEAR(hemisphere_integral([&](const Vec3& h) { return ggx::d(h, alpha) * h.z; }, nt, 64), 1.0, 2e-3) << alpha;
    for (float theta_o : {0.0f, 0.5f, 1.0f, 1.4f}) {
      const Vec3 wo = dir(theta_o, 0.3f);
      const double albedo = hemisphere_integral([&](const Vec3& wi) { return brdf(wo, wi, alpha) * wi.z; }, nt, 200);
      EXPECT_LE(albedo, 1.0 + 2e-3) << alpha << " " << theta_o;
      // single-scattering GGX loses energy as roughness grows (no multiple scattering)
      EXPECT_GT(albedo, alpha <= 0.2f ? 0.85 : alpha <= 0.5f ? 0.6 : 0.25) << alpha << " " << theta_o;
      // at alpha = 1 and normal incidence the albedo is exactly 1 - ln 2
      if (alpha == 1.0f && theta_o == 0.0f) {
        EXPECT_NEAR(albedo, 1.0 - std::log(2.0), 2e-3);
      }
      // visible normals and reflected directions: densities that integrate to 1 (and to the
      // fraction of reflections above the horizon)
      EXPECT_NEAR(hemisphere_integral([&](const Vec3& h) { return ggx::visible_normal_pdf(wo, h, alpha); }, nt, 200), 1.0, 5e-3);
      EXPECT_LE(hemisphere_integral([&](const Vec3& wi) { return ggx::reflection_pdf(wo, wi, alpha); }, nt, 200), 1.0 + 5e-3);
    }
  }
}

TEST(Microfacet, NearlySmoothLobesStayFiniteAtTheirPeak) {
  // found on DamagedHelmet: with alpha 1e-4 the textbook form cos^2 (a^2 - 1) + 1 cancels to 0 or
  // below near h = n, and D (and so the lobe's pdf, and the MIS weight) became infinite
  const float alpha = 1e-4f;
  for (float tilt : {0.0f, 1e-7f, 1e-5f, 1e-4f, 1e-3f}) {
    const Vec3 h = glm::normalize(Vec3(tilt, 0.5f * tilt, 1.0f));
    const float d = ggx::d(h, alpha);
    EXPECT_TRUE(std::isfinite(d) && d > 0.0f) << tilt << " " << d;
    // the closed form at the peak: D(n) = 1 / (pi alpha^2)
    if (tilt == 0.0f) EXPECT_NEAR(d * (M_PI * alpha * alpha), 1.0, 1e-5);
  }
  const Vec3 wo = glm::normalize(Vec3(0.3f, 0.0f, 1.0f));
  for (uint32_t i = 0; i < 20000; ++i) {
    const BsdfSample s = ggx::sample_reflection(wo, alpha, Vec2(unit_float(hash_u32(i)), unit_float(hash_u32(i + 91))),
                                                [](float) { return 1.0f; });
    if (s) EXPECT_TRUE(std::isfinite(s.pdf) && is_finite(s.weight)) << i;
  }
}

TEST(Microfacet, ConductorBrdfIsReciprocal) {
  for (int i = 0; i < 500; ++i) {
    const Vec3 a = dir(1.5f * unit_float(hash_combine(1, i)), 6.28f * unit_float(hash_combine(2, i)));
    const Vec3 b = dir(1.5f * unit_float(hash_combine(3, i)), 6.28f * unit_float(hash_combine(4, i)));
    for (float alpha : {0.1f, 0.6f}) EXPECT_NEAR(brdf(a, b, alpha), brdf(b, a, alpha), 1e-5f * (1.0f + brdf(a, b, alpha)));
  }
}

TEST(Microfacet, SampledReflectionsFollowTheirPdf) {
  // chi-square of 400k sampled directions in 12 x 24 (cos theta, phi) bins against the pdf
  for (float alpha : {0.2f, 0.5f}) {
    for (float theta_o : {0.5f, 1.1f}) {
      const Vec3 wo = dir(theta_o, 0.0f);
      const int nt = 12, np = 24, n = 400000;
      std::vector<double> observed(nt * np, 0.0), expected(nt * np, 0.0);
      for (int i = 0; i < n; ++i) {
        const Vec2 u(unit_float(hash_combine(7, i)), unit_float(hash_combine(8, i)));
        const Vec3 h = ggx::sample_visible_normal(wo, alpha, u);
        const Vec3 wi = 2.0f * glm::dot(wo, h) * h - wo;
        if (wi.z <= 0.0f) continue;
        const int bt = std::min(nt - 1, int(wi.z * nt));
        float phi = std::atan2(wi.y, wi.x);
        if (phi < 0.0f) phi += 2.0f * float(M_PI);
        const int bp = std::min(np - 1, int(phi / (2.0f * float(M_PI)) * np));
        observed[bt * np + bp] += 1.0;
      }
      const int sub = 16;
      for (int bt = 0; bt < nt; ++bt)
        for (int bp = 0; bp < np; ++bp) {
          double s = 0.0;
          for (int a = 0; a < sub; ++a)
            for (int b = 0; b < sub; ++b) {
              const double mu = (bt + (a + 0.5) / sub) / nt, phi = 2.0 * M_PI * (bp + (b + 0.5) / sub) / np;
              s += ggx::reflection_pdf(wo, dir(float(std::acos(mu)), float(phi)), alpha);
            }
          expected[bt * np + bp] = s / (sub * sub) * (1.0 / nt) * (2.0 * M_PI / np) * n;
        }
      double chi2 = 0.0;
      int dof = 0;
      for (size_t i = 0; i < observed.size(); ++i) {
        if (expected[i] < 5.0) continue;
        chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
        ++dof;
      }
      // 99.9 % quantile of chi-square with dof degrees of freedom, Wilson-Hilferty
      const double z = 3.09, k = dof - 1;
      const double critical = k * std::pow(1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k)), 3.0);
      std::printf("alpha %.1f theta_o %.1f: chi2 %.1f over %d bins (99.9%% critical %.1f)\n", alpha, theta_o, chi2, dof, critical);
      EXPECT_LT(chi2, critical) << alpha << " " << theta_o;
      EXPECT_GT(dof, 100);
    }
  }
}

}  // namespace
}  // namespace lancer
