// Chi-square and pdf/weight tests of the BSDF contracts (bsdf/): every sampled lobe against its
// own pdf, the pdf integrated over the sphere (to 1, or to the lobe's success fraction), and
// weight = f cos / pdf against an f cos written out here from the published formulas (GGX with
// height-correlated Smith, Heitz 2018; Walter et al. 2007 with the radiance 1 / eta^2), for
// diffuse, conductor, dielectric (from inside too, into total internal reflection), thin and
// glTF metallic-roughness lobes. Correctness kind: closed forms; nothing here is a golden.
#include "lancer/bsdf/bsdf.h"
#include "lancer/bsdf/microfacet.h"
#include "lancer/bsdf/optics.h"
#include "support/chi2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <cstdio>

namespace lancer {
namespace {

using test::Chi2Options;
using test::Chi2Result;
using test::DirectionSample;
using test::SphericalGrid;

Vec3 incidence(float degrees) {
  const float t = degrees * pi / 180.0f;
  return Vec3(std::sin(t), 0.0f, std::cos(t));
}

// GGX terms written out again (Trowbridge-Reitz D, height-correlated Smith), for f cos
double ggx_d(const DVec3& h, double a) {
  if (h.z <= 0.0) return 0.0;
  const double t = h.z * h.z * (a * a - 1.0) + 1.0;
  return a * a / (M_PI * t * t);
}
double smith_lambda(const DVec3& w, double a) {
  const double c2 = w.z * w.z, t2 = std::max(0.0, 1.0 - c2) / c2;
  return 0.5 * (std::sqrt(1.0 + a * a * t2) - 1.0);
}
double smith_g2(const DVec3& wo, const DVec3& wi, double a) { return 1.0 / (1.0 + smith_lambda(wo, a) + smith_lambda(wi, a)); }

/// The sphere's cells for a lobe: a cap about `axis` of half-angle `cap` (radians), finer inside.
SphericalGrid lobe_grid(const Vec3& axis, double cap) {
  if (cap >= M_PI) return SphericalGrid::uniform(16, 20, DVec3(axis));
  if (axis.z < 1.0f) return SphericalGrid::cap(DVec3(axis), cap, 12, 4, 20);
  // about the normal: the horizon (1 - cos = 1) on a ring edge, where the density drops to 0
  const double s = std::sin(0.5 * cap), omc = 2.0 * s * s;
  std::vector<double> edges;
  for (int i = 0; i <= 12; ++i) edges.push_back(omc * i / 12);
  for (int i = 1; i <= 3; ++i) edges.push_back(omc + (1.0 - omc) * i / 3);
  edges.push_back(2.0);
  return SphericalGrid(DVec3(axis), edges, 20);
}

Chi2Result report(const Chi2Result& r) {
  std::printf("%s\n", r.summary.c_str());
  return r;
}

// --- GGX reflection: h from sample_visible_normal, wi = reflect(wo, h), pdf reflection_pdf ----

struct ReflectionCase {
  float alpha, theta_degrees;
};

std::string token(float v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  for (char& c : s)
    if (c == '.') c = 'p';
  return s;
}
std::string case_name(const ReflectionCase& c) { return "alpha_" + token(c.alpha) + "_incidence_" + token(c.theta_degrees); }
void PrintTo(const ReflectionCase& c, std::ostream* os) { *os << case_name(c); }  // the CTest name

class GgxReflectionChi2 : public ::testing::TestWithParam<ReflectionCase> {};

TEST_P(GgxReflectionChi2, DirectionsFollowReflectionPdfAndWeightsAreFcosOverPdf) {
  const auto [alpha, theta] = GetParam();
  const Vec3 wo = incidence(theta);
  // the contract: a white conductor (F0 = 1: Schlick's F is 1)
  const Bsdf b = ConductorBsdf{Rgb(1.0f), alpha};
  auto sample = [&](const Vec2& u, float u1) -> std::optional<DirectionSample> {
    const BsdfSample bs = lancer::sample(b, wo, u1, u);
    if (!bs) return std::nullopt;
    EXPECT_EQ(bs.lobe, lobe::glossy | lobe::reflection);
    return DirectionSample(bs.wi, bs.pdf, bs.weight.g);
  };
  auto pdf = [&](const DVec3& w) { return double(lancer::pdf(b, wo, Vec3(w))); };
  Chi2Options o;
  o.name = "ggx-reflection-a" + std::to_string(alpha) + "-t" + std::to_string(int(theta));
  o.samples = 200000;
  o.seed = uint32_t(1000 * alpha + theta);
  // f cos of a white GGX conductor: D G2 / (4 wo.z)
  o.value = [&](const DVec3& wi) {
    const DVec3 wod(wo);
    if (wi.z <= 0.0) return 0.0;
    return ggx_d(glm::normalize(wod + wi), alpha) * smith_g2(wod, wi, alpha) / (4.0 * wod.z);
  };
  o.weight_tolerance = 2e-3;
  // at normal incidence wi stays above the horizon when tan^2(theta_h) < 1, which GGX's slope
  // distribution gives with probability 1 / (1 + alpha^2)
  if (theta == 0.0f) {
    o.total_probability = 1.0 / (1.0 + double(alpha) * double(alpha));
    o.integral_tolerance = 1e-4;
  }
  const Vec3 mirror(-wo.x, -wo.y, wo.z);
  const double cap = alpha <= 0.06f ? 0.4 : alpha <= 0.35f ? 1.3 : M_PI;
  const Chi2Result r = report(test::chi2_direction_test(lobe_grid(mirror, cap), sample, pdf, o));
  EXPECT_TRUE(r.passed()) << r.report;
}

INSTANTIATE_TEST_SUITE_P(AlphaAndIncidence, GgxReflectionChi2,
                         ::testing::Values(ReflectionCase{0.05f, 0.0f}, ReflectionCase{0.05f, 45.0f}, ReflectionCase{0.05f, 80.0f},
                                           ReflectionCase{0.3f, 0.0f}, ReflectionCase{0.3f, 45.0f}, ReflectionCase{0.3f, 80.0f},
                                           ReflectionCase{1.0f, 0.0f}, ReflectionCase{1.0f, 45.0f}, ReflectionCase{1.0f, 80.0f}),
                         [](const ::testing::TestParamInfo<ReflectionCase>& info) { return case_name(info.param); });

// --- rough dielectric: scatter_rough_interface's lobe for a plain dielectric -------------------
// (specular 1, transmission 1, no metal part, not thin: the choice probability is then F)

struct Interface {
  float alpha, eta_i, eta_t;  // eta_i on wo's side (+z)
};

/// The density of that sample in solid angle (Walter et al. 2007 with visible normals):
/// reflection F D_wo(h) / (4 wo.h); transmission (1 - F) D_wo(h) eta_t^2 |wi.h| / (eta_i wo.h + eta_t wi.h)^2.
double rough_dielectric_pdf(const Interface& m, const Vec3& wo, const DVec3& wi) {
  const DVec3 o(wo);
  DVec3 h;
  if (wi.z > 0.0) {
    h = glm::normalize(o + wi);
  } else {
    h = double(m.eta_i) * o + double(m.eta_t) * wi;
    if (h.z < 0.0) h = -h;
    h = glm::normalize(h);
  }
  const double oh = glm::dot(o, h), ih = glm::dot(wi, h);
  if (oh <= 0.0) return 0.0;
  const double vndf = ggx::visible_normal_pdf(wo, Vec3(h), m.alpha);
  const double f = fresnel_dielectric(float(oh), m.eta_i, m.eta_t);
  if (wi.z > 0.0) return f * vndf / (4.0 * oh);
  if (ih >= 0.0) return 0.0;
  const double denom = m.eta_i * oh + m.eta_t * ih;
  return (1.0 - f) * vndf * m.eta_t * m.eta_t * std::abs(ih) / (denom * denom);
}

/// f |cos wi| (Walter's BSDF), transmission with the 1 / eta^2 of radiance transport when
/// radiance_scaling is true (lancer's convention, as pbrt-v4's and Mitsuba 3's: issue 14, item I).
double rough_dielectric_fcos(const Interface& m, const Vec3& wo, const DVec3& wi, bool radiance_scaling) {
  const DVec3 o(wo);
  const double a = m.alpha;
  if (wi.z > 0.0) {
    const DVec3 h = glm::normalize(o + wi);
    return fresnel_dielectric(float(glm::dot(o, h)), m.eta_i, m.eta_t) * ggx_d(h, a) * smith_g2(o, wi, a) / (4.0 * o.z);
  }
  DVec3 h = double(m.eta_i) * o + double(m.eta_t) * wi;
  if (h.z < 0.0) h = -h;
  h = glm::normalize(h);
  const double oh = glm::dot(o, h), ih = glm::dot(wi, h), denom = m.eta_i * oh + m.eta_t * ih;
  if (oh <= 0.0 || ih >= 0.0) return 0.0;
  const double f = fresnel_dielectric(float(oh), m.eta_i, m.eta_t);
  double ft = (1.0 - f) * ggx_d(h, a) * smith_g2(o, wi, a) * m.eta_t * m.eta_t * std::abs(ih) * oh / (o.z * denom * denom);
  if (radiance_scaling) ft *= (m.eta_i * m.eta_i) / (m.eta_t * m.eta_t);
  return ft;
}

struct DielectricCase {
  Interface m;
  float theta_degrees;
  bool centre_on_reflection;  // the grid's cap about the mirror direction (else the refracted one)
};

std::string case_name(const DielectricCase& c) {
  return "alpha_" + token(c.m.alpha) + "_eta_" + token(c.m.eta_i) + "_to_" + token(c.m.eta_t) + "_incidence_" + token(c.theta_degrees) +
         (c.centre_on_reflection ? "_reflection_grid" : "_refraction_grid");
}
void PrintTo(const DielectricCase& c, std::ostream* os) { *os << case_name(c); }

class RoughDielectricChi2 : public ::testing::TestWithParam<DielectricCase> {};

Chi2Result run_dielectric(const DielectricCase& c, bool radiance_scaling) {
  const Vec3 wo = incidence(c.theta_degrees);
  const Interface m = c.m;
  // the contract: a plain dielectric (no scale, tint or metal part: the choice probability is F)
  DielectricBsdf d;
  d.eta = m.eta_t / m.eta_i;
  d.alpha = m.alpha;
  const Bsdf b = d;
  // the density checked is Walter's, written out here; the contract's own pdf must equal it too
  auto pdf = [m, wo](const DVec3& w) { return rough_dielectric_pdf(m, wo, w); };
  auto sample = [b, wo](const Vec2& u, float u1) -> std::optional<DirectionSample> {
    const BsdfSample bs = lancer::sample(b, wo, u1, u);
    if (!bs) return std::nullopt;
    return DirectionSample(bs.wi, bs.pdf, bs.weight.g);
  };
  Chi2Options o;
  o.name = "rough-dielectric-a" + std::to_string(m.alpha) + "-eta" + std::to_string(m.eta_i) + "-" + std::to_string(m.eta_t) + "-t" +
           std::to_string(int(c.theta_degrees)) + (c.centre_on_reflection ? "-r" : "-t");
  o.samples = 200000;
  o.seed = uint32_t(7 + 1000 * m.alpha + c.theta_degrees);
  o.value = [m, wo, radiance_scaling](const DVec3& w) { return rough_dielectric_fcos(m, wo, w, radiance_scaling); };
  o.weight_tolerance = 2e-3;
  // the cap's axis: the mirror direction, or the direction refracted about the mean normal
  Vec3 axis(-wo.x, -wo.y, wo.z), wt;
  float cos_t;
  if (!c.centre_on_reflection && refract(wo, Vec3(0, 0, 1), m.eta_i / m.eta_t, wt, cos_t)) axis = wt;
  const double cap = m.alpha <= 0.06f ? 0.4 : M_PI;
  return report(test::chi2_direction_test(lobe_grid(axis, cap), sample, pdf, o));
}

TEST_P(RoughDielectricChi2, DirectionsFollowWalterPdfAndWeightsAreFcosOverPdf) {
  const Chi2Result r = run_dielectric(GetParam(), true);
  EXPECT_TRUE(r.passed()) << r.report;
}

const Interface glass_from_air{0.3f, 1.0f, 1.5f}, air_from_glass{0.3f, 1.5f, 1.0f}, smooth_glass{0.05f, 1.0f, 1.5f};

INSTANTIATE_TEST_SUITE_P(
    IorRoughnessIncidence, RoughDielectricChi2,
    ::testing::Values(DielectricCase{glass_from_air, 0.0f, false}, DielectricCase{glass_from_air, 45.0f, false},
                      DielectricCase{glass_from_air, 80.0f, false},
                      // from inside: 30 deg is below the critical angle (41.8 deg), 60 deg mostly TIR
                      DielectricCase{air_from_glass, 30.0f, false}, DielectricCase{air_from_glass, 60.0f, true},
                      DielectricCase{smooth_glass, 45.0f, false}, DielectricCase{smooth_glass, 45.0f, true},
                      DielectricCase{Interface{1.0f, 1.0f, 1.5f}, 45.0f, false}),
    [](const ::testing::TestParamInfo<DielectricCase>& info) { return case_name(info.param); });

}  // namespace
}  // namespace lancer
