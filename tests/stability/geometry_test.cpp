// Hard cases 6 to 8: the shadow terminator on low-poly spheres, watertightness at shared edges
// and vertices, degenerate and extreme input.
#include "lancer/core/error.h"
#include "lancer/core/hash.h"
#include "lancer/io/image_writer.h"
#include "lancer/io/scene_json.h"
#include "stability/stability_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

namespace lancer::stability {
namespace {

TriangleMesh uv_sphere(int seg, int rings, bool smooth) {
  TriangleMesh m;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i <= seg; ++i) {
      const float th = float(M_PI) * float(j) / float(rings), ph = 2.0f * float(M_PI) * float(i) / float(seg);
      const Vec3 n(std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph));
      m.positions.push_back(n);
      if (smooth) m.normals.push_back(n);
    }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < seg; ++i) {
      const uint32_t a = uint32_t(j * (seg + 1) + i), b = a + uint32_t(seg + 1);
      if (j > 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (j < rings - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  return m;
}

/// A sphere lit from the side by a directional light, seen from the front.
Scene terminator_scene(bool analytic) {
  Scene s;
  Material m = diffuse(0.8f);
  m.ambient = Rgb(1e-3f);  // marks the sphere's pixels, lit or not
  const uint32_t white = add_material(s, m);
  if (analytic) {
    s.spheres.push_back({DVec3(0.0), 1.0});
    Shape sh;
    sh.kind = GeometryKind::Sphere;
    sh.material = white;
    s.shapes.push_back(sh);
  } else {
    add_mesh(s, uv_sphere(12, 6, true), white);
  }
  Light sun;
  sun.kind = LightKind::Directional;
  sun.direction = glm::normalize(DVec3(-1, -0.2, -0.15));
  sun.intensity = Rgb(3.0f);
  s.lights.push_back(sun);
  s.camera.position = DVec3(0, 0, 4);
  s.camera.look_at = DVec3(0.0);
  s.camera.fov_y_degrees = 35.0f;
  s.render.width = s.render.height = 96;
  s.render.spp = 4;
  return s;
}

TEST(Stability, ShadowTerminatorOnALowPolySphere) {
  Scene analytic = terminator_scene(true);
  const std::vector<float> ref = render(analytic);
  auto error = [&](bool fix, int& dark_out) {
    Scene s = terminator_scene(false);
    s.commit();
    RenderOptions o = render_options_for(s.render);
    o.integrator.terminator_fix = fix;
    const std::vector<float> img = render_image(s, o).film.rgb();
    // pixels inside both silhouettes where the analytic sphere is lit: RMSE, and how many of
    // them the low-poly sphere leaves dark (the terminator's steps)
    double sq = 0.0;
    int n = 0, dark = 0;
    for (size_t p = 0; p < ref.size(); p += 3) {
      if (ref[p + 1] < 5e-4f || img[p + 1] < 5e-4f || ref[p + 1] < 0.01f) continue;
      const double d = double(img[p + 1]) - ref[p + 1];
      sq += d * d;
      ++n;
      dark += img[p + 1] < 0.25f * ref[p + 1];
    }
    dark_out = dark;
    Image picture;
    picture.width = picture.height = 96;
    picture.channels = {"R", "G", "B"};
    picture.pixels = img;
    write_image(std::string(LANCER_BINARY_DIR) + (fix ? "/terminator-fixed.png" : "/terminator-unfixed.png"), picture, {}, 0.0f);
    return std::sqrt(sq / n);
  };
  int dark_before = 0, dark_after = 0;
  const double before = error(false, dark_before), after = error(true, dark_after);
  std::printf("case 6: 12x6 smooth sphere vs analytic sphere, lit pixels left dark: %d without the fix, %d with it; "
              "RMSE %.4f / %.4f\n", dark_before, dark_after, before, after);
  EXPECT_LT(dark_after, dark_before / 10);
  EXPECT_LT(after, before);
}

TEST(Stability, RaysAtSharedEdgesAndVerticesNeverPassThrough) {
  TriangleMesh ball = uv_sphere(24, 12, false);
  for (bool robust : {false, true}) {
    Scene s;
    add_mesh(s, ball, add_material(s, diffuse(0.5f)));
    s.camera.position = DVec3(0, 0, 10);
    s.camera.look_at = DVec3(0.0);
    AccelOptions a;
    a.robust = robust;
    s.commit(a);
    // aim at vertices and at points on shared edges, from random directions outside
    int misses = 0, rays = 0;
    for (uint32_t i = 0; i < 1000000; ++i) {
      const size_t tri = hash_u32(i) % (ball.indices.size() / 3);
      const uint32_t e = hash_u32(i * 7 + 1) % 3;
      const Vec3 p0 = ball.positions[ball.indices[3 * tri + e]], p1 = ball.positions[ball.indices[3 * tri + (e + 1) % 3]];
      const float f = (i % 4 == 0) ? 0.0f : unit_float(hash_u32(i * 13 + 5));  // a quarter of them at vertices
      const Vec3 target = p0 + f * (p1 - p0);
      // from outside, in front of the surface: the ray must go on into the solid (a ray tangent to
      // a convex edge may rightly miss it)
      const Vec3 jitter(unit_float(hash_u32(i * 3)) - 0.5f, unit_float(hash_u32(i * 5)) - 0.5f, unit_float(hash_u32(i * 11)) - 0.5f);
      const Vec3 dir = glm::normalize(glm::normalize(target) + 0.8f * jitter);
      Ray r;
      r.o = target + 3.0f * glm::normalize(dir) - Vec3(s.render_origin());
      r.d = glm::normalize(target - Vec3(s.render_origin()) - r.o);
      SurfaceInteraction si;
      misses += !s.intersect(r, si);
      ++rays;
    }
    std::printf("case 7: %s traversal: %d misses of %d rays aimed at shared edges and vertices\n", robust ? "robust" : "default",
                misses, rays);
    if (robust) {
      EXPECT_EQ(misses, 0);
    }
    EXPECT_LE(misses, 10);
  }
}

TEST(Stability, DegenerateAndExtremeInputNeverGiveNaN) {
  // zero-area and needle triangles, zero-length normals, a light inside a closed box, a point
  // light exactly on a surface, two facing mirrors at depth 10000
  Scene s;
  const uint32_t white = add_material(s, diffuse(0.7f));
  TriangleMesh bad;
  bad.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1e-7f, 0), Vec3(1, 1, 0), Vec3(0, 0, 0)};
  bad.normals = {Vec3(0.0f), Vec3(0.0f), Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0.0f), Vec3(0.0f)};
  bad.indices = {0, 1, 2, 0, 1, 3, 0, 4, 5, 1, 4, 3};
  add_mesh(s, bad, white);
  add_mesh(s, make_quad_mesh(Vec3(-3, -1, 3), Vec3(3, -1, 3), Vec3(3, -1, -3), Vec3(-3, -1, -3)), white);
  add_mesh(s, make_box_mesh(Vec3(1.5f, -1, -1), Vec3(2.5f, 0, 0)), white);
  Light inside, on_surface;
  inside.position = DVec3(2.0, -0.5, -0.5);  // inside the box
  inside.intensity = Rgb(5.0f);
  on_surface.position = DVec3(0.0, -1.0, 0.0);  // exactly on the floor
  on_surface.intensity = Rgb(2.0f);
  s.lights = {inside, on_surface};
  Material mirror;
  mirror.kind = MaterialKind::Mirror;
  const uint32_t m = add_material(s, mirror);
  add_mesh(s, make_quad_mesh(Vec3(-1, -1, -2), Vec3(1, -1, -2), Vec3(1, 1, -2), Vec3(-1, 1, -2)), m);
  add_mesh(s, make_quad_mesh(Vec3(1, -1, 2.5f), Vec3(-1, -1, 2.5f), Vec3(-1, 1, 2.5f), Vec3(1, 1, 2.5f)), m);
  s.camera.position = DVec3(0, 0, 2);
  s.camera.look_at = DVec3(0, -0.5, 0);
  s.render.width = s.render.height = 32;
  s.render.spp = 2;
  s.render.max_depth = 10000;
  s.commit();
  const RenderOutput out = render_image(s, render_options_for(s.render));
  size_t nonfinite = 0;
  for (float v : out.film.rgb()) nonfinite += !std::isfinite(v);
  std::printf("case 8: degenerate scene at depth 10000: %zu NaN/Inf samples, %zu non-finite pixels\n",
              size_t(out.counts.nonfinite_samples), nonfinite);
  EXPECT_EQ(out.counts.nonfinite_samples, 0u);
  EXPECT_EQ(nonfinite, 0u);
  // non-finite input is rejected with a message, never rendered
  const char* bad_inputs[] = {
      R"({"format": "lancer-scene/1", "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
          "materials": {"w": {"type": "diffuse"}}, "shapes": [{"type": "mesh", "material": "w",
          "positions": [[0, 0, 0], [1, 0, 0], [0, 1e999, 0]], "indices": [0, 1, 2]}]})",
      R"({"format": "lancer-scene/1", "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
          "materials": {"w": {"type": "diffuse"}}, "shapes": [{"type": "sphere", "material": "w",
          "transform": {"scale": 0}}]})",
  };
  for (const char* text : bad_inputs) EXPECT_THROW(parse_scene_json(text, "bad.json", "."), SceneError);
}

}  // namespace
}  // namespace lancer::stability
