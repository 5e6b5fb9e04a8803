// AOVs against closed forms from the scene description: the depth, normal, albedo and position
// of a plane seen head-on (any filter, pinhole or thin lens), the normal of a tilted quad, the
// albedo of glass and metal as OIDN asks for it, and coverage against the colour of a unit
// emitter over black (the same filter and weights: an invariance between two film channels).
#include "lancer/render/aov.h"
#include "lancer/render/renderer.h"
#include "lancer/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lancer {
namespace {

constexpr double eye_z = 3.7;      // the camera on +z looks at the origin
constexpr double fov_y = 40.0;
constexpr int width = 16, height = 12;

/// A quad of half-size `half` in the plane z = 0 (rotated by tilt degrees about x), material m.
Scene plane_scene(const Material& m, float half = 10.0f, double tilt = 0.0) {
  Scene s;
  s.materials.push_back(m);
  const float c = float(std::cos(tilt * pi / 180.0)), sn = float(std::sin(tilt * pi / 180.0));
  auto at = [&](float x, float y) { return Vec3(x, y * c, -y * sn); };
  s.meshes.push_back(make_quad_mesh(at(-half, -half), at(half, -half), at(half, half), at(-half, half)));
  Shape plane;
  plane.geometry = 0;
  plane.material = 0;
  s.shapes.push_back(plane);
  s.camera.position = DVec3(0, 0, eye_z);
  s.camera.look_at = DVec3(0, 0, 0);
  s.camera.up = DVec3(0, 1, 0);
  s.camera.fov_y_degrees = float(fov_y);
  s.render.width = width, s.render.height = height, s.render.spp = 9, s.render.seed = 5;
  s.render.max_depth = 2;
  s.render.background = Rgb(0.0f);
  return s;
}

Image render_aovs(Scene& s, const std::string& filter, uint8_t aovs = aov::all) {
  s.render.filter = filter;
  s.commit();
  RenderOptions o = render_options_for(s.render);
  o.aovs = aovs;
  o.threads = 2;
  return render_image(s, o).film.to_image();
}

int channel(const Image& img, const std::string& name) {
  for (int c = 0; c < img.channel_count(); ++c)
    if (img.channels[size_t(c)] == name) return c;
  ADD_FAILURE() << "no channel " << name;
  return 0;
}

Material diffuse(const Rgb& albedo) {
  Material m;
  m.kind = MaterialKind::Diffuse;
  m.albedo = albedo;
  return m;
}

TEST(Aov, APlaneSeenHeadOnHasItsDepthNormalAlbedoAndPosition) {
  const Rgb albedo(0.25f, 0.5f, 0.75f);
  const double tan_y = std::tan(fov_y * pi / 360.0), tan_x = tan_y * width / height;
  for (const char* filter : {"box", "tent", "gaussian", "mitchell"}) {
    for (const float aperture : {0.0f, 0.3f}) {
      Scene s = plane_scene(diffuse(albedo));
      s.camera.aperture_radius = aperture;
      s.camera.focus_distance = 2.0f;  // out of focus: lens rays meet the plane at other points
      const Image img = render_aovs(s, filter);
      const float radius = render_options_for(s.render).filter.radius;
      const std::string at = std::string(filter) + (aperture > 0.0f ? " thin lens" : " pinhole");
      for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
          // Z is the distance along the view axis, the same at every pixel (not the ray length)
          EXPECT_NEAR(img.at(x, y, channel(img, "Z")), eye_z, 1e-6 * eye_z) << at << " pixel " << x << "," << y;
          EXPECT_NEAR(img.at(x, y, channel(img, "normal.X")), 0.0f, 1e-6f) << at;
          EXPECT_NEAR(img.at(x, y, channel(img, "normal.Y")), 0.0f, 1e-6f) << at;
          EXPECT_NEAR(img.at(x, y, channel(img, "normal.Z")), 1.0f, 1e-6f) << at;
          EXPECT_FLOAT_EQ(img.at(x, y, channel(img, "albedo.R")), albedo.r) << at;
          EXPECT_FLOAT_EQ(img.at(x, y, channel(img, "albedo.G")), albedo.g) << at;
          EXPECT_FLOAT_EQ(img.at(x, y, channel(img, "albedo.B")), albedo.b) << at;
          EXPECT_EQ(img.at(x, y, channel(img, "A")), 1.0f) << at;
          EXPECT_NEAR(img.at(x, y, channel(img, "position.Z")), 0.0f, 1e-6f) << at;
          if (aperture > 0.0f || std::string(filter) == "mitchell") continue;  // negative lobes, lens: no simple bound
          // a pinhole's positive-weight mean position lies in the plane patch its filter sees
          const double x0 = (2.0 * (x + 0.5 - radius) / width - 1.0) * tan_x * eye_z;
          const double x1 = (2.0 * (x + 0.5 + radius) / width - 1.0) * tan_x * eye_z;
          const double y0 = (1.0 - 2.0 * (y + 0.5 + radius) / height) * tan_y * eye_z;
          const double y1 = (1.0 - 2.0 * (y + 0.5 - radius) / height) * tan_y * eye_z;
          const float px = img.at(x, y, channel(img, "position.X")), py = img.at(x, y, channel(img, "position.Y"));
          EXPECT_GE(px, x0 - 1e-5) << at;
          EXPECT_LE(px, x1 + 1e-5) << at;
          EXPECT_GE(py, y0 - 1e-5) << at;
          EXPECT_LE(py, y1 + 1e-5) << at;
        }
      }
    }
  }
}

TEST(Aov, TheNormalOfATiltedQuadIsItsPlanesNormalTowardsTheCamera) {
  for (const double tilt : {30.0, -50.0}) {
    Scene s = plane_scene(diffuse(Rgb(0.5f)), 10.0f, tilt);
    const Image img = render_aovs(s, "tent", aov::normal | aov::depth);
    // the plane's normal is (0, sin tilt, cos tilt): on the camera's side (+z) either way
    const double n_y = std::sin(tilt * pi / 180.0), n_z = std::cos(tilt * pi / 180.0);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        EXPECT_NEAR(img.at(x, y, channel(img, "normal.X")), 0.0, 1e-6) << tilt;
        EXPECT_NEAR(img.at(x, y, channel(img, "normal.Y")), n_y, 1e-6) << tilt;
        EXPECT_NEAR(img.at(x, y, channel(img, "normal.Z")), n_z, 1e-6) << tilt;
      }
    }
    // tilted back (tilt > 0), the plane's top is farther than its bottom along the view axis
    const int c = channel(img, "Z");
    EXPECT_EQ(img.at(width / 2, 0, c) > img.at(width / 2, height - 1, c), tilt > 0) << tilt;
  }
}

TEST(Aov, AlbedoIsWhatOidnAsksForGlassAndMetal) {
  EXPECT_EQ(albedo_of(DiffuseBsdf{Rgb(0.2f, 0.4f, 0.6f)}), Rgb(0.2f, 0.4f, 0.6f));
  EXPECT_EQ(albedo_of(ConductorBsdf{Rgb(0.9f, 0.6f, 0.3f), 0.0f}), Rgb(0.9f, 0.6f, 0.3f));  // F0
  EXPECT_EQ(albedo_of(DielectricBsdf{}), Rgb(1.0f));
  EXPECT_EQ(albedo_of(ThinDielectricBsdf{}), Rgb(1.0f));
  GltfPbrBsdf pbr;
  pbr.base_color = Rgb(0.2f, 0.4f, 0.6f);
  pbr.metallic = 1.0f;
  EXPECT_EQ(albedo_of(pbr), pbr.base_color);  // metal: F0 = base colour
  pbr.metallic = 0.0f;
  EXPECT_EQ(albedo_of(pbr), pbr.base_color);  // opaque dielectric: the diffuse colour
  pbr.transmission = 1.0f;
  EXPECT_EQ(albedo_of(pbr), Rgb(1.0f));       // transmissive: 1
  EXPECT_EQ(albedo_of(DiffuseBsdf{Rgb(2.0f, -1.0f, 0.5f)}), Rgb(1.0f, 0.0f, 0.5f));  // within [0, 1]

  // rendered: the first visible hit's, for glass and a mirror seen head-on
  Material glass;
  glass.kind = MaterialKind::Dielectric;
  Material mirror;
  mirror.kind = MaterialKind::Mirror;
  mirror.reflectance = Rgb(0.9f, 0.6f, 0.3f);
  for (const auto& [m, expected] : {std::pair{glass, Rgb(1.0f)}, std::pair{mirror, mirror.reflectance}}) {
    Scene s = plane_scene(m);
    const Image img = render_aovs(s, "box", aov::albedo);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(img.at(x, y, channel(img, std::string("albedo.") + "RGB"[k])), expected[k]);
  }
}

TEST(Aov, CoverageAndAlbedoAreFilteredLikeTheColour) {
  // a unit emitter over black, nothing else: its colour is the filtered coverage of the pixel
  Material m = diffuse(Rgb(0.5f));
  m.emission = Rgb(1.0f);
  for (const char* filter : {"box", "tent", "gaussian"}) {
    Scene s = plane_scene(m, 0.83f);  // a small quad: its edges cross pixels
    s.render.max_depth = 0;
    const Image img = render_aovs(s, filter);
    int partial = 0, empty = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const float r = img.at(x, y, channel(img, "R")), a = img.at(x, y, channel(img, "A"));
        EXPECT_NEAR(a, r, 1e-6f) << filter << " pixel " << x << "," << y;
        EXPECT_NEAR(img.at(x, y, channel(img, "albedo.G")), 0.5f * r, 1e-6f) << filter;  // misses count 0
        const float z = img.at(x, y, channel(img, "Z"));
        if (a > 0.0f) {
          EXPECT_NEAR(z, eye_z, 1e-6 * eye_z) << filter;  // the depth of the hits only
        } else {
          EXPECT_EQ(z, std::numeric_limits<float>::infinity()) << filter;
          ++empty;
        }
        partial += a > 0.01f && a < 0.99f;
      }
    }
    EXPECT_GT(partial, 10) << filter;
    EXPECT_GT(empty, 10) << filter;
  }
}

}  // namespace
}  // namespace lancer
