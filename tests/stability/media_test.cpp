// Hard cases 2 to 5: thin glass and foil, the critical angle and grazing incidence, energy
// conservation in a white furnace, nested and touching media.
#include "lancer/bsdf/optics.h"
#include "stability/stability_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace lancer::stability {
namespace {

constexpr int W = 200, H = 8;

/// An orthographic camera looking down -z at a bright vertical line (x = 0) on a black wall at
/// z = -2, through whatever the caller adds; returns the line's centroid in pixels.
Scene line_scene() {
  Scene s;
  add_mesh(s, make_quad_mesh(Vec3(-0.01f, -1, -2), Vec3(0.01f, -1, -2), Vec3(0.01f, 1, -2), Vec3(-0.01f, 1, -2)), add_material(s, emitter(1.0f)));
  s.camera.projection = Projection::Orthographic;
  s.camera.half_height = 0.04f;  // W = 200 px over 2 * 0.04 * 25 = 2 units: 0.01 units per pixel
  s.camera.position = DVec3(0, 0, 1);
  s.camera.look_at = DVec3(0, 0, 0);
  s.render.width = W;
  s.render.height = H;
  s.render.spp = 64;
  s.render.max_depth = 32;
  s.render.light_samples = 0;
  return s;
}
constexpr double px_per_unit = W / (2.0 * 0.04 * W / H);

/// Lateral shift of a ray crossing parallel slabs (thickness, ior) tilted by angle `tilt` about y.
double slab_shift(const std::vector<std::pair<double, double>>& slabs, double tilt) {
  double shift = 0.0;
  for (auto [t, n] : slabs) {
    const double inside = std::asin(std::sin(tilt) / n);
    shift += t * std::sin(tilt - inside) / std::cos(inside);  // displacement of a tilted slab
  }
  return shift;
}

/// The centre ray of a glass sphere (ior 1.5, radius 1) under a white background: a 1-pixel
/// camera with a 1e-4 degree field of view on the sphere's axis, no min_weight cut.
RenderOutput render_sphere_centre_ray(int max_depth, int spp, int split_depth) {
  Scene s;
  s.materials.push_back(glass(1.5f));
  s.spheres.push_back({DVec3(0.0), 1.0});
  Shape sh;
  sh.kind = GeometryKind::Sphere;
  s.shapes.push_back(sh);
  s.render.background = Rgb(1.0f);
  s.render.width = s.render.height = 1;
  s.render.spp = spp;
  s.render.max_depth = max_depth;
  s.render.split_depth = split_depth;
  s.camera.position = DVec3(0, 0, 4);
  s.camera.look_at = DVec3(0.0);
  s.camera.fov_y_degrees = 1e-4f;
  s.commit();
  RenderOptions o = render_options_for(s.render);
  o.integrator.min_weight = 0.0f;
  return render_image(s, o);
}

/// What escapes along the axis within max_depth bounces, in closed form: R + T sum_{k<D} R^(k-1) T
/// with R = the normal-incidence Fresnel reflectance of 1.5 and T = 1 - R.
double sphere_centre_ray_series(int max_depth) {
  const double r = fresnel_dielectric(1.0f, 1.0f, 1.5f), t = 1.0 - r;
  double escaped = r;
  for (int k = 1; k < max_depth; ++k) escaped += t * std::pow(r, k - 1) * t;
  return escaped;
}

TEST(Stability, ThinGlassAndFoil) {
  const double tilt = glm::radians(35.0);
  // the scene is about 4 units across: the thinnest pane is 1e-6 of it
  std::printf("case 2: glass pane at 35 deg: thickness, line shift measured / analytic (px), transmittance measured / analytic\n");
  for (double t : {0.3, 1e-2, 1e-4, 4e-6}) {
    Scene s = line_scene();
    const uint32_t g = add_material(s, glass(1.5f));
    add_mesh(s, make_box_mesh(Vec3(-2, -2, -float(t) / 2), Vec3(2, 2, float(t) / 2)), g,
             glm::translate(DMat4(1.0), DVec3(0, 0, -1)) * glm::rotate(DMat4(1.0), tilt, DVec3(0, 1, 0)));
    const std::vector<float> img = render(s);
    Scene bare = line_scene();
    const std::vector<float> ref = render(bare);
    const double shift = row_centroid(img, W, H) - row_centroid(ref, W, H);
    const double expected = slab_shift({{t, 1.5}}, tilt) * px_per_unit;
    // incoherent slab transmittance with the unpolarised Fresnel reflectance at each face
    const double r = fresnel_dielectric(float(std::cos(tilt)), 1.0f, 1.5f);
    const double trans = (1 - r) * (1 - r) / (1 - r * r);
    // over the whole image: a row's two edge pixels estimate their coverage from 64 samples
    // stratified in x, so one row alone is off by up to 2/64 px of its 2 px. The 0.01 checks
    // the two faces' Fresnel losses; it does not resolve the inner reflections (the series adds
    // 0.0017 to (1 - R)^2)
    const double measured = image_sum(img) / image_sum(ref);
    std::printf("  %-8g %8.3f / %8.3f   %7.4f / %7.4f\n", t, shift, expected, measured, trans);
    EXPECT_NEAR(shift, expected, 0.5) << t;
    EXPECT_NEAR(measured, trans, 0.01) << t;
  }
  // a mirror foil 4e-6 thick: nothing of the line behind it leaks through
  Scene s = line_scene();
  Material mirror;
  mirror.kind = MaterialKind::Mirror;
  add_mesh(s, make_box_mesh(Vec3(-2, -2, -2e-6f), Vec3(2, 2, 2e-6f)), add_material(s, mirror), glm::translate(DMat4(1.0), DVec3(0, 0, -1)));
  const std::vector<float> img = render(s);
  double leak = 0.0;
  for (float v : img) leak += v;
  std::printf("case 2: mirror foil 4e-6 thick: light leaking through %g\n", leak);
  EXPECT_EQ(leak, 0.0);
}

TEST(Stability, CriticalAngleAndGrazingIncidence) {
  const double critical = std::asin(1.0 / 1.5);
  int wrong = 0;
  float last_below = 0.0f;
  for (double delta : {1e-3, 1e-4, 1e-5, 1e-6}) {
    for (int side : {-1, 1}) {
      const double theta = critical + side * delta;
      const Vec3 wo(float(std::sin(theta)), 0.0f, float(std::cos(theta)));
      Vec3 wt;
      float cos_t;
      const bool refracts = refract(wo, Vec3(0, 0, 1), 1.5f, wt, cos_t);
      const float f = refracts ? fresnel_dielectric(wo.z, cos_t, 1.5f, 1.0f) : 1.0f;
      wrong += refracts != (side < 0);  // TIR exactly past the critical angle
      EXPECT_TRUE(std::isfinite(f) && is_finite(wt));
      if (side < 0) last_below = f;
    }
  }
  std::printf("case 3: TIR misclassified within 1e-3..1e-6 rad of the critical angle: %d of 8; R at critical - 1e-6: %.5f\n",
              wrong, last_below);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(last_below, 0.95f);  // continuous: R -> 1 as the angle approaches the critical one
  for (double deg : {89.9, 89.99, 89.999}) {
    const float c = float(std::cos(glm::radians(deg)));
    const float r = fresnel_dielectric(c, 1.0f, 1.5f);
    EXPECT_GT(r, 1.0f - 8.0f * c) << deg;  // R -> 1 linearly in cos(theta) at grazing
    EXPECT_LE(r, 1.0f);
  }
}

TEST(Stability, GlassIsInvisibleInAWhiteFurnaceAndTruncationMatchesTheSeries) {
  for (int shape = 0; shape < 2; ++shape) {
    Scene s;
    const uint32_t g = add_material(s, glass(1.5f));
    if (shape == 0) {
      s.spheres.push_back({DVec3(0.0), 1.0});
      Shape sh;
      sh.kind = GeometryKind::Sphere;
      sh.material = g;
      s.shapes.push_back(sh);
    } else {
      add_mesh(s, make_box_mesh(Vec3(-0.8f), Vec3(0.8f)), g, glm::rotate(DMat4(1.0), 0.6, glm::normalize(DVec3(1, 1, 0))));
    }
    s.render.background = Rgb(1.0f);
    s.render.width = s.render.height = 48;
    s.render.spp = 4;
    s.render.max_depth = 64;
    s.camera.position = DVec3(0, 0, 4);
    s.camera.look_at = DVec3(0.0);
    s.commit();
    RenderOptions o = render_options_for(s.render);
    o.integrator.min_weight = 1e-7f;
    const RenderOutput out = render_image(s, o);
    // glass neither absorbs nor emits: all the weight a pixel misses went to paths cut at depth 64
    // or below min_weight, which the integrator reports (luminance; the background is white)
    double worst = 0.0, missing = 0.0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        const Rgb p = out.film.pixel(x, y);
        worst = std::max({worst, std::abs(double(p.r) - 1.0), std::abs(double(p.g) - 1.0), std::abs(double(p.b) - 1.0)});
        missing += (1.0 - double(p.g)) * s.render.spp;
      }
    const double samples = 48.0 * 48.0 * s.render.spp;
    std::printf("case 4: glass %s in a white furnace (depth 64): max |pixel - 1| = %.2e; weight missing %.3e, reported truncated %.3e (per sample)\n",
                shape ? "cube" : "sphere", worst, missing / samples, out.counts.truncated_weight / samples);
    // (the two agree to the film's float rounding near 1, 6e-8 a pixel: printed, not asserted).
    // No pixel misses more weight than all the cut rays carried: near a sphere's silhouette light
    // enters at grazing incidence and keeps R ~ 0.9 at each inner bounce, so where a sample falls
    // decides what it loses (the nearest stratified sample lost 0.9e-4 of its pixel, sobol's 1.7e-4)
    EXPECT_NEAR(missing, out.counts.truncated_weight, samples * 2e-7);  // 6e-8 a pixel of rounding, x 3
    EXPECT_LE(worst * s.render.spp, out.counts.truncated_weight + 1e-6);
    EXPECT_LT(out.counts.truncated_weight / samples, 1e-5);
  }
  // the centre ray of a sphere stays on its axis: escaping energy R + T sum_{k<D} R^(k-1) T
  for (int depth = 1; depth <= 5; ++depth) {
    const RenderOutput out = render_sphere_centre_ray(depth, 1, 100000);
    const double escaped = sphere_centre_ray_series(depth);
    const double lost = 1.0 - out.film.pixel(0, 0).g;
    std::printf("case 4: max depth %d: lost %.6f, series %.6f, reported truncated %.6f\n", depth, lost, 1.0 - escaped,
                out.counts.truncated_weight);
    EXPECT_NEAR(lost, 1.0 - escaped, 1e-5);
    EXPECT_NEAR(out.counts.truncated_weight, lost, 1e-5);
  }
}

TEST(Stability, ChoosingOneGlassLobePastTheSplitDepthKeepsTheSeriesMean) {
  // split_depth 0: every glass hit continues along one lobe, chosen by the share of the image
  // its weight carries (R or 1 - R here) and weighted by 1 / its probability. The centre ray's
  // mean over many samples must still be the series of the test above (a closed form); one sample
  // is 1 (escaped) or 0 (cut), sigma <= 0.2, so at 65536 samples 4e-3 is 5 sigma. Leaving out
  // the 1 / p weight would give R^2 = 0.0016 at depth 1.
  constexpr int spp = 65536;
  for (int depth : {1, 2, 3, 6}) {
    const RenderOutput out = render_sphere_centre_ray(depth, spp, 0);
    const double escaped = sphere_centre_ray_series(depth);
    const double mean = out.film.pixel(0, 0).g, cut = out.counts.truncated_weight / double(spp);
    std::printf("split depth 0, max depth %d: mean %.5f, series %.5f; cut %.5f, series %.5f; rays %llu\n", depth,
                mean, escaped, cut, 1.0 - escaped,
                static_cast<unsigned long long>(out.counts.camera + out.counts.reflection + out.counts.refraction));
    EXPECT_NEAR(mean, escaped, 4e-3) << depth;
    EXPECT_NEAR(cut, 1.0 - escaped, 4e-3) << depth;
    // one ray per bounce: at most depth + 1 rays a sample
    EXPECT_LE(out.counts.camera + out.counts.reflection + out.counts.refraction, uint64_t(depth + 1) * spp);
  }
}

TEST(Stability, NestedAndTouchingMedia) {
  const double tilt = glm::radians(30.0);
  const DMat4 place = glm::translate(DMat4(1.0), DVec3(0, 0, -1)) * glm::rotate(DMat4(1.0), tilt, DVec3(0, 1, 0));
  // glass (0.2 thick) touching water (0.3 thick); the water box reaches 0.01 into the glass and
  // has the higher priority, so the glass-water interface is a single real crossing
  {
    Scene s = line_scene();
    const uint32_t g = add_material(s, glass(1.5f, 1)), w = add_material(s, glass(1.33f, 2));
    add_mesh(s, make_box_mesh(Vec3(-2, -2, 0.0f), Vec3(2, 2, 0.2f)), g, place);
    add_mesh(s, make_box_mesh(Vec3(-2, -2, -0.3f), Vec3(2, 2, 0.01f)), w, place);
    const std::vector<float> img = render(s);
    Scene bare = line_scene();
    const double shift = row_centroid(img, W, H) - row_centroid(render(bare), W, H);
    const double expected = slab_shift({{0.19, 1.5}, {0.31, 1.33}}, tilt) * px_per_unit;
    std::printf("case 5: glass touching water: shift %.2f px, analytic %.2f px\n", shift, expected);
    EXPECT_NEAR(shift, expected, 0.5);
  }
  // an air gap (priority 2) inside a glass block
  {
    Scene s = line_scene();
    const uint32_t g = add_material(s, glass(1.5f, 1)), air = add_material(s, glass(1.0f, 2));
    add_mesh(s, make_box_mesh(Vec3(-2, -2, -0.3f), Vec3(2, 2, 0.3f)), g, place);
    add_mesh(s, make_box_mesh(Vec3(-2, -2, -0.1f), Vec3(2, 2, 0.1f)), air, place);
    const std::vector<float> img = render(s);
    Scene bare = line_scene();
    const double shift = row_centroid(img, W, H) - row_centroid(render(bare), W, H);
    const double expected = slab_shift({{0.4, 1.5}, {0.2, 1.0}}, tilt) * px_per_unit;
    std::printf("case 5: air gap in glass: shift %.2f px, analytic %.2f px\n", shift, expected);
    EXPECT_NEAR(shift, expected, 0.5);
  }
  // the camera inside a glass block whose far face is tilted: rays leave glass into air
  {
    Scene s = line_scene();
    const uint32_t g = add_material(s, glass(1.5f));
    TriangleMesh block = make_box_mesh(Vec3(-1, -1, -1), Vec3(1, 1, 1));
    add_mesh(s, block, g, glm::translate(DMat4(1.0), DVec3(0, 0, 0.2)));
    s.commit();
    EXPECT_EQ(s.camera_media().top(), g);
    // at normal incidence nothing bends: the line stays put, dimmed by the exit reflection and
    // brightened by eta^2 = 2.25: radiance over n^2 is what is conserved across the interface
    // (the radiance theorem), so a camera in glass sees n^2 times the radiance outside
    const std::vector<float> img = render(s);
    Scene bare = line_scene();
    const std::vector<float> ref = render(bare);
    const double shift = row_centroid(img, W, H) - row_centroid(ref, W, H);
    const double analytic = 1.5 * 1.5 * (1.0 - fresnel_dielectric(1.0f, 1.5f, 1.0f));
    std::printf("case 5: camera inside glass: shift %.3f px, transmitted %.4f (analytic %.4f)\n", shift,
                row_sum(img, W, H) / row_sum(ref, W, H), analytic);
    EXPECT_NEAR(shift, 0.0, 0.2);
    EXPECT_NEAR(row_sum(img, W, H) / row_sum(ref, W, H), analytic, 0.02);
  }
}

}  // namespace
}  // namespace lancer::stability
