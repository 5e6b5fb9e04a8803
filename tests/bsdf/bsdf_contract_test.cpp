// The BSDF contract for every material kind: sample() follows pdf() (chi-square, for the lobes
// bsdf_chi2_test.cpp does not cover: diffuse with its highlight, thin walls, glTF mixtures and
// interfaces), weight == eval / pdf and pdf == the sample's pdf wherever both exist, eval against
// f cos written out here from the published formulas, and the delta lobes against Fresnel's
// equations from the amplitude coefficients, Snell's law and total internal reflection.
// Correctness kind: closed forms and self-consistency of each contract; nothing is a golden.
#include "lancer/bsdf/bsdf.h"
#include "lancer/core/hash.h"
#include "support/chi2.h"
#include "support/counter_rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>

namespace lancer {
namespace {

using test::Chi2Options;
using test::Chi2Result;
using test::DirectionSample;
using test::SphericalGrid;

Vec3 incidence(float degrees) {
  const float t = glm::radians(degrees);
  return Vec3(std::sin(t), 0.0f, std::cos(t));
}

// ---- closed forms, in double --------------------------------------------------------------

/// Exact Fresnel reflectance from the amplitude coefficients (Born & Wolf): eta = eta_t / eta_i.
double fresnel_reference(double cos_i, double eta) {
  const double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
  if (sin2_t >= 1.0) return 1.0;
  const double cos_t = std::sqrt(1.0 - sin2_t);
  const double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t), rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

double schlick(double f0, double c) { return f0 + (1.0 - f0) * std::pow(1.0 - std::clamp(c, 0.0, 1.0), 5.0); }

double ggx_d(const DVec3& h, double a) {
  if (h.z <= 0.0) return 0.0;
  const double cos2 = h.z * h.z, tan2 = (1.0 - cos2) / cos2;
  return 1.0 / (M_PI * a * a * cos2 * cos2 * std::pow(1.0 + tan2 / (a * a), 2.0));
}
double lambda(const DVec3& w, double a) { return 0.5 * (std::sqrt(1.0 + a * a * (1.0 - w.z * w.z) / (w.z * w.z)) - 1.0); }
double g2(const DVec3& wo, const DVec3& wi, double a) { return 1.0 / (1.0 + lambda(wo, a) + lambda(wi, a)); }

/// f cos of a GGX conductor with Schlick's F0 (one channel).
double conductor_fcos(double f0, double a, const DVec3& wo, const DVec3& wi) {
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  const DVec3 h = glm::normalize(wo + wi);
  return schlick(f0, glm::dot(wo, h)) * ggx_d(h, a) * g2(wo, wi, a) / (4.0 * wo.z);
}

/// Lambert + normalised Blinn-Phong, times cos.
double diffuse_fcos(double albedo, double highlight, double e, const DVec3& wo, const DVec3& wi) {
  if (wo.z <= 0.0 || wi.z <= 0.0) return 0.0;
  const DVec3 h = glm::normalize(wo + wi);
  return (albedo / M_PI + highlight * (e + 8.0) / (8.0 * M_PI) * std::pow(std::max(0.0, h.z), e)) * wi.z;
}

/// f |cos| of a rough dielectric (Walter et al. 2007) in radiance transport (1 / eta^2).
double dielectric_fcos(double eta, double a, const DVec3& wo, const DVec3& wi) {
  if (wo.z <= 0.0) return 0.0;
  if (wi.z > 0.0) {
    const DVec3 h = glm::normalize(wo + wi);
    return fresnel_reference(glm::dot(wo, h), eta) * ggx_d(h, a) * g2(wo, wi, a) / (4.0 * wo.z);
  }
  DVec3 h = glm::normalize(wo + eta * wi);
  if (h.z < 0.0) h = -h;
  const double oh = glm::dot(wo, h), ih = glm::dot(wi, h);
  if (oh <= 0.0 || ih >= 0.0) return 0.0;
  const double denom = oh + eta * ih;
  return (1.0 - fresnel_reference(oh, eta)) * ggx_d(h, a) * g2(wo, wi, a) * std::abs(ih) * oh / (wo.z * denom * denom);
}

/// Counter-based uniforms (Philox, tests/support/counter_rng.h): a fixed sequence per seed.
struct Uniforms {
  uint32_t seed;
  uint64_t index = 0;
  explicit Uniforms(uint32_t s) : seed(s) {}
  double uniform() { return test::uniforms4(index++, seed)[0]; }
};

DVec3 random_direction(Uniforms& rng) {
  const double z = 1.0 - 2.0 * rng.uniform(), r = std::sqrt(std::max(0.0, 1.0 - z * z)), phi = 2.0 * M_PI * rng.uniform();
  return DVec3(r * std::cos(phi), r * std::sin(phi), z);
}

// ---- eval against the closed forms ---------------------------------------------------------

TEST(BsdfContract, EvalMatchesThePublishedFormulas) {
  Uniforms rng(77);
  const Bsdf diffuse = DiffuseBsdf{Rgb(0.6f), Rgb(0.3f), 20.0f};
  const Bsdf conductor = ConductorBsdf{Rgb(0.9f, 0.6f, 0.3f), 0.3f};
  DielectricBsdf glass;
  glass.alpha = 0.25f;
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    DVec3 wo = random_direction(rng), wi = random_direction(rng);
    wo.z = std::abs(wo.z) + 1e-3;  // wo above, on the side the frame is turned to
    wo = glm::normalize(wo);
    const Vec3 o(wo), w(wi);
    auto near = [](double got, double want) { return std::abs(got - want) <= 2e-3 * std::abs(want) + 1e-6; };
    EXPECT_TRUE(near(eval(diffuse, o, w).g, diffuse_fcos(0.6, 0.3, 20.0, wo, wi))) << i;
    EXPECT_TRUE(near(eval(conductor, o, w).r, conductor_fcos(0.9, 0.3, wo, wi))) << i;
    EXPECT_TRUE(near(eval(conductor, o, w).b, conductor_fcos(0.3, 0.3, wo, wi))) << i;
    for (const float eta : {1.5f, 1.0f / 1.5f}) {
      glass.eta = eta;
      const double want = dielectric_fcos(eta, 0.25, wo, wi), got = eval(Bsdf(glass), o, w).g;
      EXPECT_TRUE(near(got, want)) << i << " eta " << eta << " got " << got << " want " << want;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
}

// ---- sample, pdf and eval agree, for every kind --------------------------------------------

struct Named {
  const char* name;
  Bsdf b;
  uint8_t mask;
};

std::vector<Named> every_kind() {
  GltfPbrBsdf plastic;
  plastic.base_color = Rgb(0.2f, 0.5f, 0.8f);
  plastic.metallic = 0.3f;
  plastic.alpha = 0.2f;
  GltfPbrBsdf frosted = plastic;
  frosted.transmission = 0.7f;
  frosted.interface = GltfPbrBsdf::Interface::Volume;
  frosted.volume = {1.5f, 0.2f, 0.7f, Rgb(0.05f), Rgb(0.5f)};
  GltfPbrBsdf sheet = frosted;
  sheet.interface = GltfPbrBsdf::Interface::Thin;
  sheet.thin = {1.5f, 0.2f, 0.7f, Rgb(0.05f), Rgb(0.5f)};
  DielectricBsdf tinted{1.33f, 0.4f, 0.8f, Rgb(0.1f, 0.0f, 0.0f), Rgb(0.9f, 0.8f, 0.7f)};
  return {{"diffuse", DiffuseBsdf{Rgb(0.6f), Rgb(0.3f), 20.0f}, lobe::all},
          {"conductor", ConductorBsdf{Rgb(0.9f, 0.6f, 0.3f), 0.3f}, lobe::all},
          {"dielectric", tinted, lobe::all},
          {"dielectric_inside", DielectricBsdf{1.0f / 1.5f, 0.3f}, lobe::all},
          {"thin", ThinDielectricBsdf{1.5f, 0.2f, 1.0f, Rgb(0.0f), Rgb(0.8f)}, lobe::glossy | lobe::reflection},
          {"gltf_opaque_mixture", plastic, lobe::all},
          {"gltf_opaque_glossy", plastic, lobe::glossy | lobe::reflection},
          {"gltf_volume", frosted, lobe::all},
          {"gltf_thin", sheet, lobe::all}};
}

TEST(BsdfContract, WeightIsEvalOverPdfAndPdfIsTheSamplesOwn) {
  for (const Named& k : every_kind()) {
    Uniforms rng(test::chi2_seed(k.name));
    uint64_t samples = 0;
    for (float theta : {0.0f, 30.0f, 60.0f, 85.0f}) {
      const Vec3 wo = incidence(theta);
      for (int i = 0; i < 4000; ++i) {
        const BsdfSample s = sample(k.b, wo, float(rng.uniform()), Vec2(float(rng.uniform()), float(rng.uniform())), k.mask);
        if (!s) continue;
        ++samples;
        const float p = pdf(k.b, wo, s.wi, k.mask);
        const Rgb f = eval(k.b, wo, s.wi, k.mask);
        ASSERT_NEAR(p, s.pdf, 2e-3f * s.pdf) << k.name << " theta " << theta;
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(s.weight[c], f[c] / s.pdf, 2e-3f * f[c] / s.pdf + 1e-6f) << k.name << " theta " << theta;
        EXPECT_TRUE(s.lobe & k.mask & (lobe::diffuse | lobe::glossy)) << k.name;
      }
    }
    EXPECT_GT(samples, 8000u) << k.name;
  }
}

// ---- chi-square for the lobes bsdf_chi2_test.cpp does not cover ------------------------------

struct KindCase {
  Named k;
  float theta;
};
void PrintTo(const KindCase& c, std::ostream* os) { *os << c.k.name << " at " << c.theta; }  // test names without bytes

class BsdfKindChi2 : public ::testing::TestWithParam<KindCase> {};

TEST_P(BsdfKindChi2, SampledDirectionsFollowThePdf) {
  const Named& k = GetParam().k;
  const float theta = GetParam().theta;
  const Vec3 wo = incidence(theta);
  auto sampler = [&](const Vec2& u, float u1) -> std::optional<DirectionSample> {
    const BsdfSample s = sample(k.b, wo, u1, u, k.mask);
    if (!s) return std::nullopt;
    return DirectionSample(s.wi, s.pdf, s.weight.g);
  };
  auto density = [&](const DVec3& w) { return double(pdf(k.b, wo, Vec3(w), k.mask)); };
  Chi2Options o;
  o.name = std::string("bsdf-") + k.name + "-" + std::to_string(int(theta));
  o.samples = 200000;
  o.seed = test::chi2_seed(o.name);
  o.value = [&](const DVec3& w) { return double(eval(k.b, wo, Vec3(w), k.mask).g); };
  o.weight_tolerance = 2e-3;
  const Chi2Result r = test::chi2_direction_test(SphericalGrid::uniform(16, 24, DVec3(0, 0, 1)), sampler, density, o);
  std::printf("%s\n", r.summary.c_str());
  EXPECT_TRUE(r.passed()) << r.report;
}

std::vector<KindCase> chi2_cases() {
  std::vector<KindCase> cases;
  for (const Named& k : every_kind()) {
    if (std::string(k.name) == "conductor" || std::string(k.name).rfind("dielectric", 0) == 0) continue;  // bsdf_chi2_test
    for (float theta : {20.0f, 70.0f}) cases.push_back({k, theta});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Kinds, BsdfKindChi2, ::testing::ValuesIn(chi2_cases()),
                         [](const ::testing::TestParamInfo<KindCase>& info) {
                           return std::string(info.param.k.name) + "_incidence_" + std::to_string(int(info.param.theta));
                         });

// ---- delta lobes ------------------------------------------------------------------------------

TEST(BsdfContract, SmoothDielectricSplitsByFresnelWithSnellAndTotalInternalReflection) {
  for (const double eta : {1.5, 1.0 / 1.5, 1.33}) {
    const double critical = eta < 1.0 ? std::asin(eta) : M_PI / 2;
    for (double deg = 0.0; deg < 89.5; deg += 0.5) {
      const double t = glm::radians(deg);
      const Vec3 wo(float(std::sin(t)), 0.0f, float(std::cos(t)));
      const DeltaLobes d = delta_lobes(Bsdf(DielectricBsdf{float(eta), 0.0f}), wo);
      const double r = fresnel_reference(std::cos(t), eta);
      ASSERT_GE(d.count, 1);
      EXPECT_TRUE(d.lobes[0].lobe & lobe::reflection);
      EXPECT_NEAR(d.lobes[0].weight.g, r, 2e-5) << eta << " " << deg;
      EXPECT_NEAR(d.lobes[0].wi.x, -wo.x, 1e-6f);  // the mirror direction
      EXPECT_NEAR(d.lobes[0].wi.z, wo.z, 1e-6f);
      if (t > critical + 1e-4) {
        EXPECT_EQ(d.count, 1) << "total internal reflection at " << deg << " (eta " << eta << ")";
        EXPECT_NEAR(d.lobes[0].weight.g, 1.0f, 1e-6f);
        continue;
      }
      if (t < critical - 1e-4) {
        ASSERT_EQ(d.count, 2) << eta << " " << deg;
        const BsdfSample& tr = d.lobes[1];
        EXPECT_TRUE(tr.lobe & lobe::transmission);
        // Snell: sin(theta_t) = sin(theta_i) / eta, on the other side, in the plane of incidence
        EXPECT_NEAR(std::sqrt(tr.wi.x * tr.wi.x + tr.wi.y * tr.wi.y), std::sin(t) / eta, 2e-6);
        EXPECT_LT(tr.wi.z, 0.0f);
        EXPECT_LE(tr.wi.x, 0.0f);
        EXPECT_NEAR(tr.wi.y, 0.0f, 1e-7f);
        // what is not reflected is transmitted, as radiance scaled by 1 / eta^2
        EXPECT_NEAR(tr.weight.g * eta * eta, 1.0 - r, 2e-5) << eta << " " << deg;
      }
    }
  }
}

TEST(BsdfContract, SmoothMirrorThinWallAndGltfDeltaLobes) {
  const Vec3 wo = incidence(40.0f);
  const double c = std::cos(glm::radians(40.0));
  const DeltaLobes m = delta_lobes(Bsdf(ConductorBsdf{Rgb(0.9f, 0.5f, 0.2f), 0.0f}), wo);
  ASSERT_EQ(m.count, 1);
  EXPECT_NEAR(m.lobes[0].weight.g, schlick(0.5, c), 1e-6);
  // a thin wall: reflection F and straight transmission (1 - F) tint, no 1 / eta^2
  const DeltaLobes t = delta_lobes(Bsdf(ThinDielectricBsdf{1.5f, 0.0f, 1.0f, Rgb(0.0f), Rgb(0.8f)}), wo);
  ASSERT_EQ(t.count, 2);
  EXPECT_NEAR(t.lobes[0].weight.g, fresnel_reference(c, 1.5), 2e-6);
  EXPECT_NEAR(t.lobes[1].weight.g, 0.8 * (1.0 - fresnel_reference(c, 1.5)), 2e-6);
  EXPECT_EQ(t.lobes[1].wi, -wo);
  // glTF smooth: the specular layer's Fresnel, dielectric and metal mixed (spec Appendix B)
  GltfPbrBsdf g;
  g.base_color = Rgb(0.8f, 0.4f, 0.2f);
  g.metallic = 0.25f;
  g.alpha = 0.0f;
  const DeltaLobes gl = delta_lobes(Bsdf(g), wo);
  ASSERT_EQ(gl.count, 1);
  EXPECT_NEAR(gl.lobes[0].weight.g, 0.75 * schlick(0.04, c) + 0.25 * schlick(0.4, c), 1e-5);
}

TEST(BsdfContract, LobesAreWhatEachKindDeclares) {
  EXPECT_EQ(lobes(Bsdf(DiffuseBsdf{})), lobe::diffuse | lobe::reflection);
  EXPECT_EQ(lobes(Bsdf(ConductorBsdf{Rgb(1.0f), 0.0f})), lobe::delta | lobe::reflection);
  EXPECT_EQ(lobes(Bsdf(ConductorBsdf{Rgb(1.0f), 0.2f})), lobe::glossy | lobe::reflection);
  EXPECT_EQ(lobes(Bsdf(DielectricBsdf{1.5f, 0.0f})), lobe::delta | lobe::reflection | lobe::transmission);
  // delta lobes have no density: eval and pdf are 0 everywhere
  const Vec3 wo = incidence(30.0f), wi(-wo.x, -wo.y, wo.z);
  EXPECT_EQ(eval(Bsdf(ConductorBsdf{Rgb(1.0f), 0.0f}), wo, wi), Rgb(0.0f));
  EXPECT_EQ(pdf(Bsdf(DielectricBsdf{1.5f, 0.0f}), wo, wi), 0.0f);
}

}  // namespace
}  // namespace lancer
