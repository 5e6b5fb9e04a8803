// Transport bugs A-L of the transport-core review, each checked against something lancer does not
// compute: a closed form from the scene description (numerical quadrature of the light's polygon,
// Fresnel and Snell by hand), an invariance (a scene rotated or mirrored as a whole, the back of a
// thin surface against its front) or two equivalent descriptions (generated against explicit
// tangents, flat against smooth normals, either winding of the same mesh).
#include "lancer/core/log.h"
#include "lancer/io/gltf_loader.h"
#include "lancer/io/scene_json.h"
#include "lancer/render/renderer.h"
#include "support/gltf_fixture.h"
#include "support/png_encode.h"
#include "support/test_scenes.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>

namespace lancer {
namespace {

using nlohmann::json;
using test::GltfFixture;

RenderOutput render(Scene& s, const std::function<void(RenderOptions&)>& tweak = {}) {
  s.commit();
  RenderOptions o = render_options_for(s.render);
  if (tweak) tweak(o);
  return render_image(s, o);
}

Scene scene_from_json(const std::string& text) {
  set_warnings_enabled(false);
  Scene s = parse_scene_json(text, "test.json", ".");
  set_warnings_enabled(true);
  return s;
}

Scene scene_from_gltf(const GltfFixture& f) {
  set_warnings_enabled(false);
  GltfOptions options;
  options.default_lights = false;  // the fixtures bring their own lights
  Scene s = parse_gltf(f.text(), "test.gltf", ".", options);
  set_warnings_enabled(true);
  s.render.width = s.render.height = 4;  // glTF files carry no render settings
  s.render.spp = 4;
  return s;
}

Rgb mean(const Film& film) {
  Rgb sum(0.0f);
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) sum += film.pixel(x, y);
  return sum / float(film.width() * film.height());
}

// ---- A: quad lights that are not exact rectangles ------------------------------------------

/// Irradiance at x (normal +y) from a one-sided polygon facing down with radiance(point), by
/// midpoint quadrature over a fine subdivision of the triangles (0,1,2), (0,2,3).
double polygon_irradiance(const std::array<DVec3, 4>& v, const std::function<double(const DVec3&)>& radiance,
                          const DVec3& x = DVec3(0.0)) {
  double e = 0.0;
  const int n = 300;
  for (const auto& tri : {std::array<DVec3, 3>{v[0], v[1], v[2]}, std::array<DVec3, 3>{v[0], v[2], v[3]}}) {
    const DVec3 a = tri[0], ab = (tri[1] - tri[0]) / double(n), ac = (tri[2] - tri[0]) / double(n);
    const double cell = 0.5 * glm::length(glm::cross(ab, ac));
    const DVec3 nl = glm::normalize(glm::cross(tri[1] - tri[0], tri[2] - tri[0]));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        // the two small triangles of cell (i, j): upright one, and the inverted one when it fits
        for (int k = 0; k < (i + j + 1 < n ? 2 : 1); ++k) {
          const DVec3 c = k == 0 ? a + (double(i) + 1.0 / 3) * ab + (double(j) + 1.0 / 3) * ac
                                 : a + (double(i) + 2.0 / 3) * ab + (double(j) + 2.0 / 3) * ac;
          const DVec3 d = c - x;
          const double r2 = glm::dot(d, d), r = std::sqrt(r2);
          const double cos_x = d.y / r, cos_l = -glm::dot(nl, d) / r;
          if (cos_x > 0.0 && cos_l > 0.0) e += radiance(c) * cos_x * cos_l / r2 * cell;
        }
      }
    }
  }
  return e;
}

std::string plane_under_quad_light(const std::array<DVec3, 4>& v) {
  return fmt::format(R"({{"format": "lancer-scene/1",
    "camera": {{"position": [0, 0.5, 0], "look_at": [0, 0, 0], "up": [0, 0, -1], "fov_y": 0.001}},
    "render": {{"width": 2, "height": 2, "spp": 4, "light_samples": 64}},
    "materials": {{"white": {{"type": "diffuse", "albedo": 0.5}}}},
    "shapes": [{{"type": "quad", "material": "white", "vertices": [[-5, 0, 5], [5, 0, 5], [5, 0, -5], [-5, 0, -5]]}}],
    "lights": [{{"type": "quad", "radiance": 1, "vertices": [[{}, {}, {}], [{}, {}, {}], [{}, {}, {}], [{}, {}, {}]]}}]}})",
                     v[0].x, v[0].y, v[0].z, v[1].x, v[1].y, v[1].z, v[2].x, v[2].y, v[2].z, v[3].x, v[3].y, v[3].z);
}

TEST(TransportFixes, A_QuadLightsThatAreNotExactRectanglesStillLight) {
  // a rectangle rotated by 30 degrees and rounded to 4 decimals, a parallelogram, a trapezoid
  std::array<DVec3, 4> rotated;
  const DVec3 corners[4] = {{-0.5, 1, -0.3}, {0.5, 1, -0.3}, {0.5, 1, 0.3}, {-0.5, 1, 0.3}};
  for (int i = 0; i < 4; ++i) {
    const DVec3 r(DMat4(glm::rotate(DMat4(1.0), glm::radians(30.0), DVec3(0, 1, 0))) * glm::dvec4(corners[i], 1.0));
    rotated[size_t(i)] = glm::round(r * 1e4) / 1e4;
  }
  const std::array<std::array<DVec3, 4>, 3> lights = {
      rotated,
      std::array<DVec3, 4>{DVec3(-0.5, 1, -0.3), DVec3(0.5, 1, -0.3), DVec3(0.8, 1, 0.3), DVec3(-0.2, 1, 0.3)},
      std::array<DVec3, 4>{DVec3(-0.6, 1, -0.3), DVec3(0.6, 1, -0.3), DVec3(0.3, 1, 0.3), DVec3(-0.3, 1, 0.3)}};
  for (const auto& v : lights) {
    for (const char* strategy : {"area", "solid-angle"}) {
      const double expected = 0.5 / M_PI * polygon_irradiance(v, [](const DVec3&) { return 1.0; });
      Scene copy = scene_from_json(plane_under_quad_light(v));
      copy.render.light_sampling = std::string(strategy) == "area" ? LightSampling::Area : LightSampling::SolidAngle;
      const Rgb l = mean(render(copy).film);
      EXPECT_NEAR(l.g, expected, 0.01 * expected) << strategy << " " << v[2].x;
    }
  }
}

TEST(TransportFixes, A_PenumbraRotatedAsAWholeKeepsItsBrightness) {
  // invariance: the whole scene (shapes, area light, camera) rotated by 30 degrees about y
  auto load = [] {
    set_warnings_enabled(false);
    Scene s = load_scene_json(std::string(LANCER_SOURCE_DIR) + "/scenes/penumbra.json");
    set_warnings_enabled(true);
    s.render.width = s.render.height = 32;
    s.render.spp = 16;
    return s;
  };
  Scene straight = load(), turned = load();
  const DMat4 r = glm::rotate(DMat4(1.0), glm::radians(30.0), DVec3(0, 1, 0));
  for (Shape& sh : turned.shapes) sh.world_from_object = r * sh.world_from_object;
  for (Light& l : turned.lights) l.position = DVec3(r * glm::dvec4(l.position, 1.0)), l.direction = DVec3(r * glm::dvec4(l.direction, 0.0));
  turned.camera.position = DVec3(r * glm::dvec4(turned.camera.position, 1.0));
  turned.camera.look_at = DVec3(r * glm::dvec4(turned.camera.look_at, 1.0));
  const float a = mean(render(straight).film).g, b = mean(render(turned).film).g;
  EXPECT_GT(a, 0.05f);
  EXPECT_NEAR(b, a, 0.02f * a);
}

// ---- B: escaping inside an absorbing medium ------------------------------------------------

TEST(TransportFixes, B_RayEscapingInsideAnOpenAbsorbingPaneIsFinite) {
  Scene s = scene_from_json(R"({"format": "lancer-scene/1",
    "camera": {"position": [0, 0, 2], "look_at": [0, 0, 0], "fov_y": 30},
    "render": {"width": 8, "height": 8, "spp": 1, "background": 1},
    "materials": {"glass": {"type": "dielectric", "ior": 1.5, "absorption": {"color": [1, 0.5, 0.5], "distance": 1}}},
    "shapes": [{"type": "quad", "material": "glass", "vertices": [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]}]})");
  const RenderOutput out = render(s);
  EXPECT_EQ(out.counts.nonfinite_samples, 0u);
  const Rgb c = out.film.pixel(4, 4);
  EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
  // red is not absorbed: what enters the pane is not lost to absorption
  EXPECT_GT(c.r, c.g + 0.2f);
}

// ---- glTF fixtures: a textured, optionally normal-mapped quad -----------------------------------

struct QuadMesh {
  std::array<Vec3, 4> p;
  std::array<Vec2, 4> uv{Vec2(0, 1), Vec2(1, 1), Vec2(1, 0), Vec2(0, 0)};
  bool normals = true;
  bool tangents = false;
  Vec4 tangent{1, 0, 0, 1};
};

int add_quad(GltfFixture& f, const QuadMesh& q, int material) {
  std::vector<float> pos, nrm, uv, tan;
  const Vec3 n = glm::normalize(glm::cross(q.p[1] - q.p[0], q.p[3] - q.p[0]));
  for (int i = 0; i < 4; ++i) {
    pos.insert(pos.end(), {q.p[size_t(i)].x, q.p[size_t(i)].y, q.p[size_t(i)].z});
    nrm.insert(nrm.end(), {n.x, n.y, n.z});
    uv.insert(uv.end(), {q.uv[size_t(i)].x, q.uv[size_t(i)].y});
    tan.insert(tan.end(), {q.tangent.x, q.tangent.y, q.tangent.z, q.tangent.w});
  }
  const uint32_t idx[6] = {0, 1, 2, 0, 2, 3};
  json attributes;
  auto attribute = [&](const std::vector<float>& data, const char* type, int comps) {
    const int v = f.view(data.data(), data.size() * 4);
    return f.accessor({{"bufferView", v}, {"componentType", 5126}, {"count", data.size() / size_t(comps)}, {"type", type}});
  };
  json a;
  a["POSITION"] = attribute(pos, "VEC3", 3);
  if (q.normals) a["NORMAL"] = attribute(nrm, "VEC3", 3);
  a["TEXCOORD_0"] = attribute(uv, "VEC2", 2);
  if (q.tangents) a["TANGENT"] = attribute(tan, "VEC4", 4);
  const int iv = f.view(idx, sizeof idx);
  const int ia = f.accessor({{"bufferView", iv}, {"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}});
  f.j["meshes"].push_back({{"primitives", {{{"attributes", a}, {"indices", ia}, {"material", material}}}}});
  return int(f.j["meshes"].size() - 1);
}

/// A 2x2 texture of one RGBA8 colour, or a 2x1 texture of two, as a PNG data URI; nearest, clamped.
int add_texture(GltfFixture& f, const std::vector<unsigned char>& rgba, int w, int h) {
  const std::vector<unsigned char> png = test::encode_png_rgba8(w, h, rgba);
  f.j["images"].push_back({{"uri", "data:image/png;base64," + test::base64(png)}});
  f.j["samplers"].push_back({{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 33071}, {"wrapT", 33071}});
  f.j["textures"].push_back({{"source", f.j["images"].size() - 1}, {"sampler", f.j["samplers"].size() - 1}});
  return int(f.j["textures"].size() - 1);
}

void add_point_light(GltfFixture& f, const Vec3& at, float intensity, float range = 0.0f) {
  // intensity in lancer's radiometric units; glTF's candela are 683 times that (docs/gltf.md)
  json l = {{"type", "point"}, {"intensity", intensity * 683.0f}};
  if (range > 0.0f) l["range"] = range;
  f.j["extensions"]["KHR_lights_punctual"]["lights"].push_back(l);
  const int index = int(f.j["extensions"]["KHR_lights_punctual"]["lights"].size() - 1);
  f.root({{"extensions", {{"KHR_lights_punctual", {{"light", index}}}}}, {"translation", {at.x, at.y, at.z}}});
}

/// A camera at `at` looking down -z (rotation quaternion xyzw), with a tiny or given field of view.
void add_camera(GltfFixture& f, const Vec3& at, const glm::vec4& rotation = {0, 0, 0, 1}, double yfov = 1e-5) {
  f.j["cameras"].push_back({{"type", "perspective"}, {"perspective", {{"yfov", yfov}, {"znear", 0.01}, {"aspectRatio", 1.0}}}});
  f.root({{"camera", f.j["cameras"].size() - 1}, {"translation", {at.x, at.y, at.z}}, {"rotation", {rotation.x, rotation.y, rotation.z, rotation.w}}});
}

json diffuse_pbr(float base = 0.8f) {
  return {{"pbrMetallicRoughness", {{"baseColorFactor", {base, base, base, 1}}, {"metallicFactor", 0}, {"roughnessFactor", 1}}},
          {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0}}}}},  // pure Lambert: f = base / pi
          {"doubleSided", true}};
}

/// Tangent-space normal (0, 0.6, 0.8) as glTF 8-bit texels, and the normal they decode to.
const std::vector<unsigned char> tilted_texels = {128, 204, 230, 255, 128, 204, 230, 255, 128, 204, 230, 255, 128, 204, 230, 255};
Vec3 tilted_normal() { return glm::normalize(Vec3(128, 204, 230) / 255.0f * 2.0f - 1.0f); }

/// A normal-mapped unit quad in the z = 0 plane facing +z (u along +x, v along -y, glTF's v down),
/// a point light and a camera looking at its centre; `mirror` puts the quad under scale [-1, 1, 1].
GltfFixture normal_mapped_quad(bool explicit_tangents, bool mirror, const Vec3& light) {
  GltfFixture f;
  json m = diffuse_pbr();
  m["normalTexture"] = {{"index", add_texture(f, tilted_texels, 2, 2)}};
  f.j["materials"].push_back(m);
  QuadMesh q;
  q.p = {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)};
  q.tangents = explicit_tangents;
  const int mesh = add_quad(f, q, 0);
  json node = {{"mesh", mesh}};
  if (mirror) node["scale"] = {-1, 1, 1};
  f.root(node);
  add_point_light(f, light, 10.0f);
  add_camera(f, Vec3(0, 0, 3));
  return f;
}

// ---- C: generated tangents, D: mirrored nodes ----------------------------------------------------

TEST(TransportFixes, C_GeneratedTangentsFollowGltfsTangentConventionAsExplicitOnesDo) {
  // the tangent-space normal (0, 0.6, 0.8) tilts the shading normal towards +y (texture up = v down)
  const Vec3 light(0, 2, 1);
  Scene generated = scene_from_gltf(normal_mapped_quad(false, false, light));
  Scene given = scene_from_gltf(normal_mapped_quad(true, false, light));
  const Vec3 n = tilted_normal();
  const Vec3 d = light;  // from the centre (origin) to the light
  const float g_generated = mean(render(generated).film).g, g_given = mean(render(given).film).g;
  const float cos_n = glm::dot(n, glm::normalize(d)), cos_g = glm::dot(Vec3(0, 0, 1), glm::normalize(d));
  EXPECT_NEAR(g_given, g_generated, 1e-4f * g_given);
  // closed form up to the light's units: the ratio to the same quad without its normal map
  GltfFixture plain;
  plain.j["materials"].push_back(diffuse_pbr());
  QuadMesh q;
  q.p = {Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(-1, 1, 0)};
  plain.root({{"mesh", add_quad(plain, q, 0)}});
  add_point_light(plain, light, 10.0f);
  add_camera(plain, Vec3(0, 0, 3));
  Scene flat = scene_from_gltf(plain);
  const float g_flat = mean(render(flat).film).g;
  EXPECT_NEAR(g_given / g_flat, cos_n / cos_g, 2e-3f);
}

TEST(TransportFixes, D_MirroredNodeRendersTheMirrorImage) {
  // invariance: mirroring the quad (node scale [-1, 1, 1]) and the light in x mirrors the image
  Scene straight = scene_from_gltf(normal_mapped_quad(true, false, Vec3(0.7f, 1.5f, 1.0f)));
  Scene mirrored = scene_from_gltf(normal_mapped_quad(true, true, Vec3(-0.7f, 1.5f, 1.0f)));
  Scene mirrored_generated = scene_from_gltf(normal_mapped_quad(false, true, Vec3(-0.7f, 1.5f, 1.0f)));
  for (Scene* s : {&straight, &mirrored, &mirrored_generated}) {
    s->camera.fov_y_degrees = 30.0f;
    s->render.width = s->render.height = 16;
    s->render.spp = 16;
    s->render.sampler = "regular";  // the same grid of positions in every pixel: symmetric under mirroring
  }
  const Film a = render(straight).film, b = render(mirrored).film, c = render(mirrored_generated).film;
  int compared = 0;
  for (int y = 4; y < 12; ++y) {
    for (int x = 4; x < 12; ++x) {
      const float expected = a.pixel(15 - x, y).g;
      ASSERT_GT(expected, 0.01f);
      EXPECT_NEAR(b.pixel(x, y).g, expected, 1e-3f * expected) << x << ", " << y;
      EXPECT_NEAR(c.pixel(x, y).g, expected, 1e-3f * expected) << x << ", " << y;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 64);
}

// ---- E: the back of a partly transmissive surface with smooth normals ----------------------------

/// A thin, partly transmissive two-sided quad in the z = 0 plane, bent by its vertex normals
/// (leaning 30 degrees outwards towards +z, as on a dome), lit and seen from -z. `as_front`
/// describes the same surface the other way round: reversed winding and negated normals, so
/// that the side it is seen from is its front.
GltfFixture bent_thin_quad(bool as_front) {
  GltfFixture f;
  json m = diffuse_pbr();
  m["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", 0.5}};
  f.j["materials"].push_back(m);
  const Vec3 p[4] = {Vec3(-2, -2, 0), Vec3(2, -2, 0), Vec3(2, 2, 0), Vec3(-2, 2, 0)};
  std::vector<float> pos, nrm;
  for (const Vec3& v : p) {
    Vec3 n = glm::normalize(Vec3(0.5f * v.x / 2.0f, 0.5f * v.y / 2.0f, 1.0f) * Vec3(1, 1, 1.2f));
    if (as_front) n = -n;
    pos.insert(pos.end(), {v.x, v.y, v.z});
    nrm.insert(nrm.end(), {n.x, n.y, n.z});
  }
  const uint32_t idx[2][6] = {{0, 1, 2, 0, 2, 3}, {0, 2, 1, 0, 3, 2}};
  const int pv = f.view(pos.data(), pos.size() * 4), nv = f.view(nrm.data(), nrm.size() * 4);
  const int iv = f.view(idx[as_front ? 1 : 0], sizeof idx[0]);
  json a = {{"POSITION", f.accessor({{"bufferView", pv}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}})},
            {"NORMAL", f.accessor({{"bufferView", nv}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}})}};
  const int ia = f.accessor({{"bufferView", iv}, {"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}});
  f.j["meshes"].push_back({{"primitives", {{{"attributes", a}, {"indices", ia}, {"material", 0}}}}});
  f.root({{"mesh", 0}});
  add_point_light(f, Vec3(0.5f, 0.5f, -1.5f), 5.0f);
  add_camera(f, Vec3(0, 0, -3), glm::vec4(0, 1, 0, 0), 0.5);  // looking towards +z
  return f;
}

TEST(TransportFixes, E_BackOfAPartlyTransmissiveSmoothSurfaceIsLitLikeItsFront) {
  // equivalent descriptions of one thin two-sided surface: seen from its back, or described the
  // other way round and seen from its front (the shadow-terminator lift belongs to the front)
  Scene back = scene_from_gltf(bent_thin_quad(false)), front = scene_from_gltf(bent_thin_quad(true));
  back.render.width = back.render.height = front.render.width = front.render.height = 8;
  const Film a = render(back).film, b = render(front).film;
  const float lit = mean(b).g;
  ASSERT_GT(lit, 0.01f);
  EXPECT_NEAR(mean(a).g, lit, 1e-3f * lit);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_NEAR(a.pixel(x, y).g, b.pixel(x, y).g, 1e-3f * lit + 1e-3f * b.pixel(x, y).g) << x << ", " << y;
}

// ---- F: KHR_lights_punctual range window -----------------------------------------------------------

TEST(TransportFixes, F_PunctualLightRangeWindowIsTheSpecsNotItsSquare) {
  // KHR_lights_punctual: attenuation = clamp(1 - (d / range)^4, 0, 1) / d^2
  auto value = [](float range) {
    GltfFixture f;
    f.j["materials"].push_back(diffuse_pbr());
    QuadMesh q;
    q.p = {Vec3(-2, -2, 0), Vec3(2, -2, 0), Vec3(2, 2, 0), Vec3(-2, 2, 0)};
    f.root({{"mesh", add_quad(f, q, 0)}});
    add_point_light(f, Vec3(0, 0, 2), 10.0f, range);
    add_camera(f, Vec3(0, 0, 3));
    Scene s = scene_from_gltf(f);
    return mean(render(s).film).g;
  };
  const float unlimited = value(0.0f);
  EXPECT_NEAR(value(4.0f) / unlimited, 1.0f - std::pow(2.0f / 4.0f, 4.0f), 1e-4f);
  EXPECT_NEAR(value(2.5f) / unlimited, 1.0f - std::pow(2.0f / 2.5f, 4.0f), 1e-4f);
}

// ---- G: textured rectangle lights -------------------------------------------------------------------

TEST(TransportFixes, G_RectangleLightTexturesAreReadAtTheMeshUvsWhenSampled) {
  // a quad light at y = 1 facing down whose uvs are rotated against its edges, with a texture red
  // for u < 0.5 and green for u >= 0.5; irradiance at (0, 0, 0.3) by quadrature over the quad
  GltfFixture f;
  const int tex = add_texture(f, {255, 0, 0, 255, 0, 255, 0, 255}, 2, 1);
  f.j["materials"].push_back(diffuse_pbr(0.5f));
  f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0}}},
                              {"emissiveFactor", {1, 1, 1}}, {"emissiveTexture", {{"index", tex}}}});
  QuadMesh floor;
  floor.p = {Vec3(-5, 0, 5), Vec3(5, 0, 5), Vec3(5, 0, -5), Vec3(-5, 0, -5)};
  f.root({{"mesh", add_quad(f, floor, 0)}});
  QuadMesh light;
  light.p = {Vec3(-0.6f, 1, -0.4f), Vec3(0.6f, 1, -0.4f), Vec3(0.6f, 1, 0.4f), Vec3(-0.6f, 1, 0.4f)};  // front -y
  light.uv = {Vec2(0, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, 0)};  // u runs along the second edge
  f.root({{"mesh", add_quad(f, light, 1)}});
  add_camera(f, Vec3(0, 0.5f, 0.3f), glm::vec4(-std::sqrt(0.5f), 0, 0, std::sqrt(0.5f)));
  Scene s = scene_from_gltf(f);
  s.render.width = s.render.height = 2;
  s.render.spp = 16;
  s.render.light_samples = 16;
  const std::array<DVec3, 4> v = {DVec3(-0.6, 1, -0.4), DVec3(0.6, 1, -0.4), DVec3(0.6, 1, 0.4), DVec3(-0.6, 1, 0.4)};
  // u = (z + 0.4) / 0.8 along the edge p0 -> p3
  const DVec3 x(0.0, 0.0, 0.3);
  const double red = polygon_irradiance(v, [](const DVec3& p) { return (p.z + 0.4) / 0.8 < 0.5 ? 1.0 : 0.0; }, x);
  const double green = polygon_irradiance(v, [](const DVec3& p) { return (p.z + 0.4) / 0.8 < 0.5 ? 0.0 : 1.0; }, x);
  for (LightSampling strategy : {LightSampling::Area, LightSampling::SolidAngle}) {
    s.render.light_sampling = strategy;
    Scene copy = scene_from_gltf(f);
    copy.render = s.render;
    const Rgb l = mean(render(copy).film);
    const double albedo = 0.5 / M_PI;
    EXPECT_NEAR(l.r, albedo * red, 0.02 * albedo * (red + green)) << light_sampling_name(strategy);
    EXPECT_NEAR(l.g, albedo * green, 0.02 * albedo * (red + green)) << light_sampling_name(strategy);
  }
}

// ---- H: MIS when the shading frame falls back to the geometric normal ------------------------------

TEST(TransportFixes, H_MisAgreesWithLobeSamplingWhenTheShadingNormalIsBelowTheViewer) {
  // a rough metal quad whose vertex normals lean 70 degrees towards +x, seen from -x at a grazing
  // angle (wo below the shading normal), lit by an area light on the viewer's side: light + lobe
  // sampling (MIS) and lobe sampling alone are two unbiased estimators of the same image
  const std::string text = R"({"format": "lancer-scene/1",
    "camera": {"position": [-3, 0.6, 0], "look_at": [0, 0, 0], "fov_y": 10},
    "render": {"width": 8, "height": 8, "spp": 256, "light_samples": 4, "glossy_samples": 4, "sampler": "independent"},
    "materials": {"metal": {"type": "mirror", "roughness": 0.9}},
    "shapes": [{"type": "mesh", "material": "metal", "positions": [[-2, 0, -2], [2, 0, -2], [2, 0, 2], [-2, 0, 2]],
                "indices": [0, 2, 1, 0, 3, 2],
                "normals": [[0.9397, 0.342, 0], [0.9397, 0.342, 0], [0.9397, 0.342, 0], [0.9397, 0.342, 0]]}],
    "lights": [{"type": "quad", "radiance": 5, "vertices": [[-3, 2.5, -1], [-1, 2.5, -1], [-1, 2.5, 1], [-3, 2.5, 1]]}]})";
  Scene mis = scene_from_json(text), lobe = scene_from_json(text);
  lobe.render.spp = 1024;  // lobe sampling alone is the noisier estimator
  const float with_mis = mean(render(mis).film).g;
  const float lobe_only = mean(render(lobe, [](RenderOptions& o) { o.integrator.glossy_mis = false; }).film).g;
  ASSERT_GT(lobe_only, 0.01f);
  EXPECT_NEAR(with_mis, lobe_only, 0.02f * lobe_only);
}

// ---- I: radiance crossing a refractive interface ----------------------------------------------------

TEST(TransportFixes, I_CameraInsideWaterSeesRadianceScaledByEtaSquared) {
  // the camera sits in a box of water (ior 1.33) looking out at normal incidence at an emitter of
  // radiance 1: L = eta^2 (1 - F0) (1 + F0^2) (F0 = ((eta - 1) / (eta + 1))^2; the next inner
  // reflection, F0^4 = 2e-7, is below the path weight cut-off)
  Scene s = scene_from_json(R"({"format": "lancer-scene/1",
    "camera": {"position": [0, 0, 0], "look_at": [0, 0, -1], "fov_y": 0.001},
    "render": {"width": 2, "height": 2, "spp": 1, "max_depth": 8},
    "materials": {"water": {"type": "dielectric", "ior": 1.33}},
    "shapes": [{"type": "box", "material": "water", "min": [-1, -1, -1], "max": [1, 1, 1]}],
    "lights": [{"type": "quad", "radiance": 1, "vertices": [[-5, -5, -3], [5, -5, -3], [5, 5, -3], [-5, 5, -3]]}]})");
  const double eta = 1.33, f0 = std::pow((eta - 1) / (eta + 1), 2.0);
  const double expected = eta * eta * (1 - f0) * (1 + f0 * f0);
  EXPECT_NEAR(mean(render(s).film).g, expected, 1e-3 * expected);
}

// ---- K: single-sided faces and shadow rays ----------------------------------------------------------

TEST(TransportFixes, K_SingleSidedFaceSeenFromBehindDoesNotBlockShadowRays) {
  // a single-sided quad between a floor and a point light, its front facing the light: from the
  // floor it is seen from behind, so it is invisible to shadow rays as to camera rays
  auto value = [](bool blocker) {
    GltfFixture f;
    f.j["materials"].push_back(diffuse_pbr());
    json single = diffuse_pbr();
    single["doubleSided"] = false;
    f.j["materials"].push_back(single);
    QuadMesh floor;
    floor.p = {Vec3(-5, 0, 5), Vec3(5, 0, 5), Vec3(5, 0, -5), Vec3(-5, 0, -5)};
    f.root({{"mesh", add_quad(f, floor, 0)}});
    if (blocker) {
      QuadMesh b;
      b.p = {Vec3(-0.5f, 2, 0.5f), Vec3(0.5f, 2, 0.5f), Vec3(0.5f, 2, -0.5f), Vec3(-0.5f, 2, -0.5f)};  // front +y
      f.root({{"mesh", add_quad(f, b, 1)}});
    }
    add_point_light(f, Vec3(0, 4, 0), 10.0f);
    // from the side, below the blocker, looking at the floor under it
    const float a = std::atan2(1.0f, 3.0f);  // pitch down towards (0, 0, 0) from (3, 1, 0)
    const glm::quat q = glm::angleAxis(glm::radians(90.0f), Vec3(0, 1, 0)) * glm::angleAxis(-a, Vec3(1, 0, 0));
    add_camera(f, Vec3(3, 1, 0), glm::vec4(q.x, q.y, q.z, q.w));
    Scene s = scene_from_gltf(f);
    return mean(render(s).film).g;
  };
  const float open = value(false);
  ASSERT_GT(open, 0.01f);
  EXPECT_NEAR(value(true), open, 1e-4f * open);
}

// ---- L: winding that disagrees with the vertex normals ------------------------------------------------

std::string glass_sphere_mesh_scene(bool flip_winding) {
  // a UV sphere of radius 0.6 with outward vertex normals, over a lit checker floor
  std::string positions, normals, indices;
  const int rings = 24, segments = 48;
  for (int i = 0; i <= rings; ++i) {
    for (int j = 0; j <= segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
      const DVec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      positions += fmt::format("{}[{:.7f}, {:.7f}, {:.7f}]", positions.empty() ? "" : ", ", 0.6 * n.x, 0.6 + 0.6 * n.y, 0.6 * n.z);
      normals += fmt::format("{}[{:.7f}, {:.7f}, {:.7f}]", normals.empty() ? "" : ", ", n.x, n.y, n.z);
    }
  }
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const int a = i * (segments + 1) + j, b = a + segments + 1;
      // counter-clockwise seen from outside: a, a + 1, b and a + 1, b + 1, b
      int t[2][3] = {{a, a + 1, b}, {a + 1, b + 1, b}};
      for (auto& tri : t) {
        if (flip_winding) std::swap(tri[1], tri[2]);
        indices += fmt::format("{}{}, {}, {}", indices.empty() ? "" : ", ", tri[0], tri[1], tri[2]);
      }
    }
  }
  return fmt::format(R"({{"format": "lancer-scene/1",
    "camera": {{"position": [0, 1.2, 2.5], "look_at": [0, 0.5, 0], "fov_y": 35}},
    "render": {{"width": 24, "height": 24, "spp": 1, "sampler": "regular"}},
    "materials": {{"floor": {{"type": "diffuse", "albedo": {{"checker": {{"even": 0.8, "odd": 0.1, "scale": 4}}}}}},
                   "glass": {{"type": "dielectric", "ior": 1.5}}}},
    "shapes": [{{"type": "quad", "material": "floor", "vertices": [[-3, 0, 3], [3, 0, 3], [3, 0, -3], [-3, 0, -3]]}},
               {{"type": "mesh", "material": "glass", "positions": [{}], "normals": [{}], "indices": [{}]}}],
    "lights": [{{"type": "point", "position": [1, 3, 2], "intensity": 20}}]}})",
                     positions, normals, indices);
}

TEST(TransportFixes, L_GlassSideFollowsTheVertexNormalsNotTheWinding) {
  // equivalent descriptions: the same sphere with either winding (pbrt-v4 and Mitsuba 3 take the
  // side from the vertex normals when a mesh has them)
  Scene a = scene_from_json(glass_sphere_mesh_scene(false)), b = scene_from_json(glass_sphere_mesh_scene(true));
  const Film fa = render(a).film, fb = render(b).film;
  int differ = 0;
  for (int y = 0; y < fa.height(); ++y)
    for (int x = 0; x < fa.width(); ++x) {
      const Rgb p = fa.pixel(x, y), q = fb.pixel(x, y);
      differ += std::abs(p.g - q.g) > 1e-3f * std::max(p.g, 1e-2f);
    }
  EXPECT_EQ(differ, 0);
}

}  // namespace
}  // namespace lancer
