// Chi-square and pdf tests of area-light sampling (light/): the directions sample_light draws
// from a reference point against light_pdf at the point where each direction meets the light
// (intersected here analytically, in double precision), for rectangles, disks, spheres and
// triangle meshes, both strategies, from near, mid, far and grazing points and inside a sphere;
// and light_pdf_direction (the light's own intersection) against the same density.
// Correctness kind: each density is checked against the sampler's histogram and integrates to the
// fraction of the light's area (or solid angle) that faces the point, computed here from the
// geometry; nothing here is a golden.
#include "lancer/light/light.h"
#include "support/chi2.h"
#include "support/emitter_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <cstdio>

namespace lancer {
namespace {

using test::Chi2Options;
using test::Chi2Result;
using test::DirectionSample;
using test::first_hit;
using test::TestHit;
using test::SphericalGrid;

constexpr float radiance = 3.0f;

/// The rotation taking +z to the light's normal in every test: no shape is axis-aligned.
DVec3 rotate(const DVec3& v) {
  const double a = 0.5, b = -0.8;  // about x, then about z
  const DVec3 r1(v.x, std::cos(a) * v.y - std::sin(a) * v.z, std::sin(a) * v.y + std::cos(a) * v.z);
  return DVec3(std::cos(b) * r1.x - std::sin(b) * r1.y, std::sin(b) * r1.x + std::cos(b) * r1.y, r1.z);
}

const DVec3 light_centre(0.3, -0.2, 1.0);

RenderLight make_rectangle() {
  RectangleLight e;
  e.edge_u = Vec3(rotate(DVec3(1.2, 0.0, 0.0)));
  e.edge_v = Vec3(rotate(DVec3(0.0, 0.8, 0.0)));
  e.corner = Vec3(light_centre - 0.5 * DVec3(e.edge_u) - 0.5 * DVec3(e.edge_v));
  e.emission.radiance = Rgb(radiance);
  prepare(e);
  return e;
}

RenderLight make_disk() {
  DiskLight e;
  e.center = Vec3(light_centre);
  e.normal = Vec3(rotate(DVec3(0.0, 0.0, 1.0)));
  e.radius = 0.6f;
  e.emission.radiance = Rgb(radiance);
  prepare(e);
  return e;
}

RenderLight make_sphere(bool two_sided) {
  SphereLight e;
  e.center = Vec3(light_centre);
  e.radius = 0.5f;
  e.emission.two_sided = two_sided;
  e.emission.radiance = Rgb(radiance);
  prepare(e);
  return e;
}

/// Three triangles: a sloped quad of two and a smaller, differently tilted one beside it, all
/// facing the light's +z side, not overlapping as seen from any of the reference points.
RenderLight make_triangles() {
  TriangleMeshLight e;
  auto p = [](double x, double y, double z) { return Vec3(light_centre + rotate(DVec3(x, y, z))); };
  auto tri = [](const Vec3& a, const Vec3& b, const Vec3& c) {
    EmitterTriangle t{a, b, c};
    t.n = glm::normalize(glm::cross(b - a, c - a));
    return t;
  };
  e.triangles.push_back(tri(p(-0.6, -0.5, 0.0), p(0.6, -0.5, 0.0), p(0.6, 0.0, 0.15)));
  e.triangles.push_back(tri(p(-0.6, -0.5, 0.0), p(0.6, 0.0, 0.15), p(-0.6, 0.0, 0.15)));
  e.triangles.push_back(tri(p(-0.4, 0.1, 0.1), p(0.5, 0.2, 0.05), p(0.0, 0.6, 0.0)));
  e.emission.radiance = Rgb(radiance);
  prepare(e);
  return e;
}

struct LightCase {
  std::string name;
  RenderLight (*make)();
  DVec3 offset;  // of the reference point from the light's centre, in the light's frame (+z = front)
  LightSampling strategy;
  bool edge_on = false;  // x close to the light's plane: the grid is a band about its normal
};

RenderLight rectangle() { return make_rectangle(); }
RenderLight disk() { return make_disk(); }
RenderLight sphere() { return make_sphere(false); }
RenderLight two_sided_sphere() { return make_sphere(true); }
RenderLight triangles() { return make_triangles(); }

void PrintTo(const LightCase& c, std::ostream* os) { *os << c.name; }  // test names without bytes

class EmitterChi2 : public ::testing::TestWithParam<LightCase> {};

TEST_P(EmitterChi2, DirectionsFollowEmitterPdfAtTheirHitPoint) {
  const LightCase& c = GetParam();
  const RenderLight e = c.make();
  const DVec3 xd = light_centre + rotate(c.offset);
  const Vec3 x(xd);
  const std::vector<Texture> no_textures;
  // the adapter: the light's sample, and its pdf where the direction meets the light. The
  // sample's direction is taken in double from x to the sampled point (the float wi is ~1e-7
  // rad off, which from 200 units misses a light's edge by 2e-5), and its pdf is checked against
  // light_pdf at that same point, as the integrator's MIS asks it for a hit point.
  uint64_t inconsistent_wi = 0, off_light = 0, direction_pdf_mismatch = 0;
  auto sample = [&](const Vec2& u, float u1) -> std::optional<DirectionSample> {
    const LightSample ls = sample_light(e, no_textures, x, u, u1, c.strategy);
    if (!ls) return std::nullopt;
    const DVec3 w = glm::normalize(DVec3(ls.p) - xd);
    if (glm::length(DVec3(ls.wi) - w) > 1e-5) ++inconsistent_wi;
    DirectionSample s(w, ls.pdf, double(ls.radiance.r) / ls.pdf);
    // the triangle sample_light picks for u1 (its CDF search: LightSample does not name it)
    uint32_t primitive = 0;
    if (const auto* m = std::get_if<TriangleMeshLight>(&e)) {
      const auto it = std::upper_bound(m->cdf.begin(), m->cdf.end(), u1);
      primitive = uint32_t(std::min(size_t(it - m->cdf.begin()), m->triangles.size() - 1));
    }
    // the hit normal as a ray would report it: the front side (ls.n faces x)
    Vec3 front = ls.n;
    if (const auto* m = std::get_if<TriangleMeshLight>(&e)) front = m->triangles[primitive].n;
    if (const auto* r = std::get_if<RectangleLight>(&e)) front = r->normal;
    if (const auto* d = std::get_if<DiskLight>(&e)) front = d->normal;
    if (const auto* sp = std::get_if<SphereLight>(&e)) front = glm::normalize(ls.p - sp->center);
    s.point_pdf = light_pdf(e, x, LightHit{ls.p, front, primitive}, c.strategy);
    if (!test::on_light(e, DVec3(ls.p), primitive)) ++off_light;
    // the light's own direction form (its own intersection) agrees, away from edges and from a
    // sphere's limb (where the area density goes as 1 / cos and a rounded direction meets it elsewhere)
    const float pd = light_pdf_direction(e, x, ls.wi, c.strategy);
    if (pd > 0.0f && std::abs(glm::dot(ls.n, ls.wi)) > 0.1f && std::abs(pd - ls.pdf) > 1e-2f * ls.pdf) ++direction_pdf_mismatch;
    return s;
  };
  // the harness asks the density and then the value at each sample's direction: one hit test
  DVec3 last_w(NAN);
  std::optional<TestHit> last_hit;
  auto hit_along = [&](const DVec3& w) -> const std::optional<TestHit>& {
    if (w != last_w) last_w = w, last_hit = first_hit(e, xd, w);
    return last_hit;
  };
  auto pdf = [&](const DVec3& w) {
    const std::optional<TestHit>& hit = hit_along(w);
    return hit ? double(light_pdf(e, x, LightHit{Vec3(hit->p), Vec3(hit->n), hit->primitive}, c.strategy)) : 0.0;
  };
  Chi2Options o;
  o.name = "emitter-" + c.name;
  o.samples = 100000;
  o.seed = test::chi2_seed(c.name);
  o.total_probability = test::reachable_fraction(e, DVec3(x), c.strategy);
  // every sampled point is on the light (checked below), but the direction to a point on its
  // edge meets the exact hit test or not by rounding: sample_triangle and SphericalRectangle
  // clamp the directions they put a few ulps outside onto the edge, ~1e-5..1e-4 of them
  o.max_edge_miss_fraction = 2e-4;
  if (std::holds_alternative<SphereLight>(e) && c.strategy == LightSampling::Area) {
    // a point of the sphere rounded outward by its float coordinates (up to ~3e-7) is seen past
    // the sphere when its cos < sqrt(2 x 3e-7 / r) ~ 1e-3: up to ~5e-4 of the samples
    o.max_edge_miss_fraction = 1e-3;
    // there the pdf goes as 1 / cos: float cos of 1e-4 (a 5e-5 fraction) differs by 1e-3
    // between sample and pdf, which round it in different orders
    o.max_mismatch_fraction = 1e-4;
    // and the density has an integrable 1 / sqrt singularity at the limb, which the cubature
    // (depth-limited) underestimates by ~3e-3 of the total
    o.integral_tolerance = 5e-3;
  }
  // radiance leaving the hit point towards x (one-sided lights emit on their front side)
  o.value = [&](const DVec3& w) {
    const std::optional<TestHit>& hit = hit_along(w);
    return hit && (test::two_sided(e) || glm::dot(hit->n, w) < 0.0) ? double(radiance) : 0.0;
  };
  const SphericalGrid grid = test::light_grid(e, xd, c.edge_on);
  const Chi2Result r = test::chi2_direction_test(grid, sample, pdf, o);
  std::printf("%s\n", r.summary.c_str());
  EXPECT_TRUE(r.passed()) << r.report;
  EXPECT_EQ(inconsistent_wi, 0u) << "samples whose wi does not point at their point";
  EXPECT_EQ(off_light, 0u) << "samples whose point is not on the light";
  EXPECT_LE(double(direction_pdf_mismatch), 1e-3 * double(r.accepted)) << "light_pdf_direction disagrees with the sample's pdf";
}

// Cases that failed before the fixes of the precision findings (kept in the suite): solid-angle
// sampling of a rectangle (SphericalRectangle) from a point 1e-3 (relative to the light's size)
// in front of the light's plane, 0.7 beyond its edge: the float acos of nearly opposite edge
// normals lost half its digits (chi2 1.3e5 on 48 dof, p = 0; closer to the plane the solid angle
// was off by up to 60 %); angles are now atan2(|cross|, dot), and within 1e-3 of the plane the
// light samples by area. Triangles 1e-3 above their plane, and at 5e-4..8e-4 sr: Arvo's
// construction put 0.2-15 % of the directions outside (spherical_sampling_chi2_test.cpp); triangle
// lights now sample by area below 2e-3 sr and within 1e-2 of their size from the plane.
const std::string failing_today[] = {""};

std::vector<LightCase> light_cases(bool failing) {
  std::vector<LightCase> cases;
  struct Shape {
    const char* name;
    RenderLight (*make)();
  };
  struct Place {
    const char* name;
    DVec3 offset;
    bool edge_on = false;
  };
  // near: 0.05 above the light; mid; small: a solid angle of ~1e-3 sr (spherical sampling at
  // small angles); far: below the 3e-4 sr cut-off where solid-angle sampling falls back to area;
  // grazing: 0.02 above the light's plane, beyond its edge; edge_on: 1e-3 above it.
  // For the triangles, near is 0.05 above the sloped quad (the third triangle then faces away),
  // grazing and edge_on see only the third triangle.
  const std::vector<Place> planar = {{"near", {0.1, 0.05, 0.05}},        {"mid", {0.7, -0.3, 1.5}},
                                     {"small", {3.0, 2.0, 25.0}},        {"far", {40.0, -20.0, 150.0}},
                                     {"grazing", {1.3, 0.4, 0.02}, true}, {"edge_on", {1.3, 0.4, 1e-3}, true}};
  std::vector<Place> mesh = planar;
  mesh[0].offset = {0.2, -0.348, 0.098};
  {
    // 0.2 beyond the middle of the third triangle's edge (b, c), 1e-3 above its plane (4.6e-3 sr)
    const DVec3 a(-0.4, 0.1, 0.1), b(0.5, 0.2, 0.05), c(0.0, 0.6, 0.0), n = glm::normalize(glm::cross(b - a, c - a));
    const DVec3 m = 0.5 * (b + c), out = m - (a + b + c) / 3.0;
    mesh[5].offset = m + 0.2 * glm::normalize(out - glm::dot(out, n) * n) + 1e-3 * n;
  }
  for (const Shape& shape : {Shape{"rectangle", rectangle}, Shape{"disk", disk}, Shape{"triangles", triangles}})
    for (const Place& place : shape.make == triangles ? mesh : planar)
      for (LightSampling s : {LightSampling::Area, LightSampling::SolidAngle})
        cases.push_back({std::string(shape.name) + "_" + place.name + "_" + light_sampling_name(s), shape.make, place.offset, s, place.edge_on});
  // spheres (radius 0.5): 0.02 above the surface, mid, far (cone of 2.5e-3 rad), and inside a
  // two-sided one (a one-sided sphere is dark from inside: EmitterChi2Plain below)
  const Place round[] = {{"near", {0.3, 0.1, 0.41}}, {"mid", {0.9, 0.6, 1.2}}, {"far", {120.0, -90.0, 150.0}}};
  for (const Place& place : round)
    for (LightSampling s : {LightSampling::Area, LightSampling::SolidAngle})
      cases.push_back({std::string("sphere_") + place.name + "_" + light_sampling_name(s), sphere, place.offset, s});
  for (LightSampling s : {LightSampling::Area, LightSampling::SolidAngle})
    cases.push_back({std::string("two_sided_sphere_inside_") + light_sampling_name(s), two_sided_sphere, {0.1, -0.2, 0.15}, s});
  std::vector<LightCase> chosen;
  for (LightCase& c : cases) {
    for (char& ch : c.name)
      if (ch == '-') ch = '_';
    const bool fails = std::find(std::begin(failing_today), std::end(failing_today), c.name) != std::end(failing_today);
    if (fails == failing) chosen.push_back(c);
  }
  return chosen;
}

std::string case_name(const ::testing::TestParamInfo<LightCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(ShapesPlacesStrategies, EmitterChi2, ::testing::ValuesIn(light_cases(false)), case_name);
INSTANTIATE_TEST_SUITE_P(DISABLED_FailingToday, EmitterChi2, ::testing::ValuesIn(light_cases(true)), case_name);

TEST(EmitterChi2Plain, OneSidedLightsAreDarkFromBehindAndSphereFromInside) {
  // no sample and no density where no light can arrive
  const std::vector<Texture> none;
  struct Case {
    RenderLight e;
    DVec3 offset;
  };
  for (const Case& c : {Case{make_rectangle(), {0.1, 0.2, -0.5}}, Case{make_disk(), {0.1, 0.2, -0.5}},
                        Case{make_sphere(false), {0.1, 0.05, -0.2}}}) {
    const Vec3 x(light_centre + rotate(c.offset));
    for (LightSampling s : {LightSampling::Area, LightSampling::SolidAngle}) {
      int sampled = 0, dense = 0;
      for (int i = 0; i < 1000; ++i) {
        const Vec2 u((i % 37 + 0.5f) / 37.0f, (i / 37 + 0.5f) / 28.0f);
        if (sample_light(c.e, none, x, u, 0.5f, s)) ++sampled;
        const DVec3 w = glm::normalize(light_centre - DVec3(x) + 0.3 * DVec3(u.x - 0.5, u.y - 0.5, 0.0));
        if (auto hit = first_hit(c.e, DVec3(x), w); hit && light_pdf(c.e, x, LightHit{Vec3(hit->p), Vec3(hit->n), 0}, s) > 0.0f) ++dense;
        if (light_pdf_direction(c.e, x, Vec3(w), s) > 0.0f) ++dense;
      }
      EXPECT_EQ(sampled, 0) << c.e.index() << " " << light_sampling_name(s);
      EXPECT_EQ(dense, 0) << c.e.index() << " " << light_sampling_name(s);
    }
  }
}

}  // namespace
}  // namespace lancer
