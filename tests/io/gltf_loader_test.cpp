// glTF loading: accessor decoding, transforms and instancing, cameras, lights, materials.
#include "lancer/core/error.h"
#include "lancer/core/log.h"
#include "lancer/io/gltf_loader.h"
#include "lancer/light/light.h"
#include "lancer/io/scene_json.h"
#include "lancer/render/renderer.h"
#include "support/gltf_fixture.h"
#include "support/test_scenes.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

using nlohmann::json;

using test::GltfFixture;

Scene load(const GltfFixture& f, const std::string& name, GltfOptions options = {}) {
  const std::string path = test::temp_dir("gltf") + "/" + name + ".gltf";
  test::write_file(path, f.text());
  set_warnings_enabled(false);
  Scene s = load_gltf(path, options);
  set_warnings_enabled(true);
  return s;
}

const std::vector<float> triangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

TEST(GltfAccessors, StridedNormalisedAndSparse) {
  GltfFixture f;
  // positions interleaved with 4 bytes of padding: stride 16
  const float interleaved[] = {0, 0, 0, -1, 2, 0, 0, -1, 0, 2, 0, -1, 2, 2, 0, -1};
  const int pv = f.view(interleaved, sizeof interleaved, 16);
  const int pos = f.accessor({{"bufferView", pv}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  // uvs as normalised unsigned bytes (2 per vertex, padded to 4 by stride)
  const unsigned char uv_bytes[] = {0, 255, 0, 0, 255, 255, 0, 0, 0, 0, 0, 0, 128, 51, 0, 0};
  const int uvv = f.view(uv_bytes, sizeof uv_bytes, 4);
  const int uv = f.accessor({{"bufferView", uvv}, {"componentType", 5121}, {"normalized", true}, {"count", 4}, {"type", "VEC2"}});
  // normals as normalised signed shorts
  const int16_t normals[] = {0, 0, 32767, 0, 0, 32767, 0, 0, 32767, 0, 0, -32768};
  const int nv = f.view(normals, sizeof normals);
  const int nrm = f.accessor({{"bufferView", nv}, {"componentType", 5122}, {"normalized", true}, {"count", 4}, {"type", "VEC3"}});
  // sparse: vertex 3 moves to (5, 6, 7)
  const uint8_t sparse_idx[] = {3};
  const float sparse_val[] = {5, 6, 7};
  const int si = f.view(sparse_idx, 1), sv = f.view(sparse_val, sizeof sparse_val);
  f.j["accessors"][size_t(pos)]["sparse"] = {{"count", 1}, {"indices", {{"bufferView", si}, {"componentType", 5121}}},
                                             {"values", {{"bufferView", sv}}}};
  const uint8_t idx[] = {0, 1, 2, 1, 3, 2};
  const int iv = f.view(idx, sizeof idx);
  const int ia = f.accessor({{"bufferView", iv}, {"componentType", 5121}, {"count", 6}, {"type", "SCALAR"}});
  f.j["meshes"].push_back({{"primitives", {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}, {"NORMAL", nrm}}}, {"indices", ia}}}}});
  f.root({{"mesh", 0}});
  const Scene s = load(f, "accessors");
  ASSERT_EQ(s.meshes.size(), 1u);
  const TriangleMesh& m = s.meshes[0];
  EXPECT_EQ(m.positions[1], Vec3(2, 0, 0));
  EXPECT_EQ(m.positions[3], Vec3(5, 6, 7));  // sparse substitution
  EXPECT_FLOAT_EQ(m.uvs[0].y, 1.0f);
  EXPECT_NEAR(m.uvs[3].x, 128.0f / 255.0f, 1e-7);
  EXPECT_NEAR(m.uvs[3].y, 0.2f, 1e-7);
  EXPECT_FLOAT_EQ(m.normals[0].z, 1.0f);
  EXPECT_FLOAT_EQ(m.normals[3].z, -1.0f);  // -32768 clamps to -1
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));
}

TEST(GltfNodes, TransformsComposeAndMeshesAreInstanced) {
  GltfFixture f;
  f.triangle_mesh(triangle);
  f.j["nodes"].push_back({{"mesh", 0}, {"translation", {0, 0, 1}}});                     // node 0: child
  f.j["nodes"].push_back({{"mesh", 0}, {"matrix", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 5, 0, 0, 1}}});  // node 1
  const double h = std::sqrt(0.5);
  f.root({{"children", {0}}, {"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}, {"scale", {2, 2, 2}}});
  f.root({{"children", {1}}});
  const Scene s = load(f, "nodes");
  ASSERT_EQ(s.shapes.size(), 2u);
  EXPECT_EQ(s.meshes.size(), 1u);  // one mesh, two shapes: instanced
  EXPECT_EQ(s.summary().instanced_shapes, 2u);
  // parent T(1,2,3) R(90 deg about y) S(2), child T(0,0,1): local (0,0,0) -> T R S (0,0,1) = (1,2,3) + R(0,0,2)
  const DVec3 p = DVec3(s.shapes[0].world_from_object * glm::dvec4(0, 0, 0, 1));
  EXPECT_NEAR(p.x, 3.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.z, 3.0, 1e-12);
  const DVec3 q = DVec3(s.shapes[1].world_from_object * glm::dvec4(1, 0, 0, 1));
  EXPECT_NEAR(q.x, 7.0, 1e-12);  // column-major matrix: scale 2, translate x 5
}

TEST(GltfCameras, PerspectiveCameraGivesTheSameImageAsTheNativeCamera) {
  GltfFixture f;
  // a big quad in the z = 0 plane, a point light, and a camera at (0.3, 0.2, 4) looking down -z
  const std::vector<float> quad = {-2, -2, 0, 2, -2, 0, 2, 2, 0, -2, -2, 0, 2, 2, 0, -2, 2, 0};
  f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {0.7, 0.5, 0.3, 1}}, {"metallicFactor", 0}}},
                              {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0}}}}}});
  f.triangle_mesh(quad, -1, 0);
  f.root({{"mesh", 0}});
  f.j["cameras"].push_back({{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"aspectRatio", 1.0}, {"znear", 0.1}}}});
  f.root({{"camera", 0}, {"translation", {0.3, 0.2, 4}}});
  f.j["extensions"]["KHR_lights_punctual"]["lights"].push_back({{"type", "point"}, {"intensity", 5 * 683}});  // 5 W/sr
  f.root({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {1, 1, 2}}});
  Scene g = load(f, "camera");
  EXPECT_EQ(g.render.width, 512);
  EXPECT_EQ(g.render.height, 512);
  EXPECT_NEAR(g.camera.fov_y_degrees, 0.5 * 180.0 / M_PI, 1e-4);

  Scene n = load(f, "camera2");  // the same geometry and light, with a native camera
  n.camera = Camera{};
  n.camera.position = DVec3(0.3, 0.2, 4);
  n.camera.look_at = DVec3(0.3, 0.2, 3);
  n.camera.fov_y_degrees = float(0.5 * 180.0 / M_PI);
  for (Scene* s : {&g, &n}) {
    s->render.width = s->render.height = 32;
    s->render.spp = 2;
    s->commit();
  }
  const std::vector<float> a = render_image(g, {}).film.rgb(), b = render_image(n, {}).film.rgb();
  ASSERT_EQ(a.size(), b.size());
  double max_diff = 0.0;
  for (size_t i = 0; i < a.size(); ++i) max_diff = std::max(max_diff, double(std::abs(a[i] - b[i])));
  EXPECT_LT(max_diff, 1e-5);
  EXPECT_GT(*std::max_element(a.begin(), a.end()), 0.01f);
}

TEST(GltfCameras, OrthographicAndSelectionByNameOrIndex) {
  GltfFixture f;
  f.triangle_mesh(triangle);
  f.root({{"mesh", 0}});
  f.j["cameras"].push_back({{"name", "persp"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.7}, {"znear", 0.1}}}});
  f.j["cameras"].push_back({{"name", "ortho"}, {"type", "orthographic"},
                            {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 100}}}});
  f.root({{"camera", 0}, {"translation", {0, 0, 5}}});
  f.root({{"camera", 1}, {"translation", {0, 0, 3}}});
  EXPECT_EQ(load(f, "c0").camera.projection, Projection::Perspective);
  GltfOptions by_name;
  by_name.camera = "ortho";
  const Scene o = load(f, "c1", by_name);
  EXPECT_EQ(o.camera.projection, Projection::Orthographic);
  EXPECT_FLOAT_EQ(o.camera.half_height, 1.0f);
  EXPECT_EQ(o.render.height * 2, o.render.width);  // xmag / ymag = 2
  GltfOptions by_index;
  by_index.camera = "1";
  EXPECT_EQ(load(f, "c2", by_index).camera.projection, Projection::Orthographic);
  GltfOptions missing;
  missing.camera = "nope";
  EXPECT_THROW(load(f, "c3", missing), UsageError);  // a bad --camera is a bad argument
}

// Geometry (closed form from the scene: where the quad must project): a file without a camera
// gets one that frames the whole model in the image whatever its aspect, set after loading as the
// command line does (--width alone on a square default once cut a wide model off at the sides).
TEST(GltfCameras, FramingCameraFitsTheModelInTallAndWideImages) {
  test::GltfFixture f;
  f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}}}, {"emissiveFactor", {1, 1, 1}}});
  f.root({{"mesh", f.quad_mesh(json::object(), 0)}, {"scale", {3, 1, 1}}});  // 6 x 2, emitting 1 on black
  for (const auto [w, h] : {std::pair{64, 128}, std::pair{128, 64}, std::pair{96, 96}}) {
    GltfOptions options;
    options.default_lights = false;
    Scene s = parse_gltf(f.text(), "framing.gltf", "", options);
    EXPECT_TRUE(s.camera.frame_scene);
    s.render.width = w;
    s.render.height = h;
    s.render.spp = 4;
    s.commit();
    const std::vector<float> rgb = render_image(s, render_options_for(s.render)).film.rgb();
    int x0 = w, x1 = -1, y0 = h, y1 = -1;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (rgb[(size_t(y) * w + x) * 3] > 0.5f) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    // inside the image with a margin, and filling the tighter side (the quad's 3:1 is wider than any of these)
    EXPECT_GT(x0, 0);
    EXPECT_LT(x1, w - 1);
    EXPECT_GT(y0, 0);
    EXPECT_LT(y1, h - 1);
    EXPECT_GE(x1 - x0 + 1, int(0.85 * w));
  }
}

TEST(GltfLights, PunctualLightsFollowNodesAndTheSpotFormula) {
  GltfFixture f;
  f.triangle_mesh(triangle);
  f.root({{"mesh", 0}});
  auto& lights = f.j["extensions"]["KHR_lights_punctual"]["lights"];
  lights.push_back({{"type", "spot"}, {"color", {1, 0.5, 0.25}}, {"intensity", 8}, {"range", 10},
                    {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}});
  lights.push_back({{"type", "directional"}, {"intensity", 2}});
  // spot at (0, 3, 0) rotated -90 deg about x: its -z axis points down (-y)
  const double h = std::sqrt(0.5);
  f.root({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 3, 0}}, {"rotation", {-h, 0, 0, h}}});
  f.root({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  const Scene s = load(f, "lights");
  ASSERT_EQ(s.lights.size(), 2u);  // lights present: no default rig
  const Light& spot = s.lights[0];
  EXPECT_EQ(spot.kind, LightKind::Spot);
  EXPECT_NEAR(spot.position.y, 3.0, 1e-12);
  EXPECT_NEAR(spot.direction.y, -1.0, 1e-12);
  EXPECT_FLOAT_EQ(spot.intensity.g, 4.0f / 683.0f);  // colour x intensity (candela) / 683 lm/W
  EXPECT_FLOAT_EQ(spot.cos_inner, std::cos(0.2f));
  EXPECT_FLOAT_EQ(spot.range, 10.0f);
  // irradiance at a point 0.35 rad off axis, 2 below the light
  const SpotLight r{Vec3(spot.position), Vec3(spot.direction), spot.intensity, spot.cos_inner, spot.cos_outer, spot.range};
  const float angle = 0.35f, d = 2.0f / std::cos(angle);
  const Vec3 p(2.0f * std::tan(angle), 1.0f, 0.0f);
  const float scale = 1.0f / std::max(0.001f, std::cos(0.2f) - std::cos(0.5f));
  const float falloff = std::pow(std::clamp((std::cos(angle) - std::cos(0.5f)) * scale, 0.0f, 1.0f), 2.0f);
  // KHR_lights_punctual's recommended range window: clamp(1 - (d / range)^4, 0, 1) / d^2; glTF
  // candela as W/sr by 683 lm/W (docs/gltf.md, light units)
  const float window = std::clamp(1.0f - std::pow(d / 10.0f, 4.0f), 0.0f, 1.0f);
  EXPECT_NEAR(sample(r, p).radiance.r, 8.0f / 683.0f * falloff * window / (d * d), 1e-8f);
  EXPECT_EQ(s.lights[1].kind, LightKind::Directional);
}

TEST(GltfMaterials, FactorsAndExtensionsMapToTheMaterial) {
  GltfFixture f;
  f.j["materials"].push_back({{"name", "glass"},
                              {"pbrMetallicRoughness", {{"baseColorFactor", {0.9, 0.8, 0.7, 0.5}}, {"metallicFactor", 0}, {"roughnessFactor", 0}}},
                              {"emissiveFactor", {1, 0.5, 0}},
                              {"alphaMode", "MASK"}, {"alphaCutoff", 0.25}, {"doubleSided", true},
                              {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 1}}},
                                              {"KHR_materials_ior", {{"ior", 2}}},  // an integer, as JSON allows
                                              {"KHR_materials_volume", {{"thicknessFactor", 1}, {"attenuationColor", {0.5, 1, 1}},
                                                                        {"attenuationDistance", 2}}},
                                              {"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}},
                                              {"KHR_materials_specular", {{"specularFactor", 0.5}, {"specularColorFactor", {1, 0.5, 1}}}}}}});
  f.triangle_mesh(triangle, -1, 0);
  f.triangle_mesh(triangle);  // default material
  f.root({{"mesh", 0}});
  f.root({{"mesh", 1}});
  const Scene s = load(f, "materials");
  ASSERT_EQ(s.materials.size(), 2u);
  const Material& g = s.materials[0];
  EXPECT_EQ(g.kind, MaterialKind::Pbr);
  EXPECT_EQ(g.albedo, Rgb(0.9f, 0.8f, 0.7f));
  EXPECT_FLOAT_EQ(g.alpha, 0.5f);
  EXPECT_EQ(g.alpha_mode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(g.alpha_cutoff, 0.25f);
  EXPECT_EQ(g.back_face, BackFace::Shade);
  EXPECT_FLOAT_EQ(g.metallic, 0.0f);
  EXPECT_FLOAT_EQ(g.transmission, 1.0f);
  EXPECT_FLOAT_EQ(g.ior, 2.0f);
  EXPECT_FALSE(g.thin_walled);
  EXPECT_NEAR(g.sigma_a.r, std::log(2.0) / 2.0, 1e-6);
  EXPECT_EQ(g.sigma_a.g, 0.0f);
  EXPECT_EQ(g.emission, Rgb(4.0f, 2.0f, 0.0f));
  EXPECT_FLOAT_EQ(g.specular_factor, 0.5f);
  EXPECT_EQ(g.specular_color, Rgb(1.0f, 0.5f, 1.0f));
  const Material& d = s.materials[1];  // the spec's default material
  EXPECT_EQ(d.albedo, Rgb(1.0f));
  EXPECT_FLOAT_EQ(d.metallic, 1.0f);
  EXPECT_FLOAT_EQ(d.roughness, 1.0f);
  EXPECT_EQ(d.back_face, BackFace::Cull);
  EXPECT_TRUE(s.lights.empty());
}

TEST(GltfLights, DefaultEnvironmentWithoutPunctualLightsEvenWithEmitters) {
  GltfFixture f;
  f.triangle_mesh(triangle);
  f.root({{"mesh", 0}});
  const Scene lit = load(f, "rig");
  EXPECT_TRUE(lit.lights.empty());
  EXPECT_TRUE(lit.environment.enabled);
  EXPECT_EQ(lit.environment.source, "built-in studio");
  GltfOptions off;
  off.default_lights = false;
  EXPECT_FALSE(load(f, "norig", off).environment.enabled);
  // an emissive surface (a decal) does not switch it off; a punctual light does
  f.j["materials"].push_back({{"emissiveFactor", {1, 1, 1}}});
  f.j["meshes"][0]["primitives"][0]["material"] = 0;
  EXPECT_TRUE(load(f, "emissive").environment.enabled);
  f.j["extensions"]["KHR_lights_punctual"]["lights"].push_back({{"type", "point"}, {"intensity", 5}});
  f.root({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  EXPECT_FALSE(load(f, "lamp").environment.enabled);
}

TEST(GltfExtensions, UnsupportedRequiredExtensionIsAnError) {
  GltfFixture f;
  f.triangle_mesh(triangle);
  f.root({{"mesh", 0}});
  f.j["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  f.j["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  try {
    load(f, "required");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("extensionsRequired lists \"KHR_draco_mesh_compression\""), std::string::npos);
  }
  GltfOptions ignore;
  ignore.ignore_required_extensions = true;
  EXPECT_EQ(load(f, "required2", ignore).shapes.size(), 1u);
}

TEST(GltfNative, NativeSceneIncludesAGltfAssetWithATransform) {
  GltfFixture f;
  f.triangle_mesh(triangle);
  f.root({{"mesh", 0}, {"translation", {1, 0, 0}}});
  const std::string dir = test::temp_dir("gltf-native");
  test::write_file(dir + "/asset.gltf", f.text());
  test::write_file(dir + "/scene.json", R"({"format": "lancer-scene/1", "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
    "shapes": [{"type": "gltf", "file": "asset.gltf", "transform": {"translate": [0, 10, 0]}}]})");
  const Scene s = load_scene_json(dir + "/scene.json");
  ASSERT_EQ(s.shapes.size(), 1u);
  const DVec3 p = DVec3(s.shapes[0].world_from_object * glm::dvec4(0, 0, 0, 1));
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  EXPECT_DOUBLE_EQ(p.y, 10.0);
  EXPECT_TRUE(s.lights.empty());  // an included asset brings its own lights only
}

TEST(GltfAnimation, NodeAnimationsAreSampledOverTheShutter) {
  GltfFixture f;
  f.triangle_mesh(triangle);
  f.root({{"mesh", 0}, {"translation", {0, 0, 0}}});
  // translation from x = 0 at t = 0 to x = 4 at t = 2 (LINEAR), and a STEP rotation
  const float times[] = {0.0f, 2.0f};
  const float values[] = {0, 0, 0, 4, 0, 0};
  const int tv = f.view(times, sizeof times), vv = f.view(values, sizeof values);
  const int in = f.accessor({{"bufferView", tv}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}});
  const int out = f.accessor({{"bufferView", vv}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}});
  nlohmann::json sampler = {{"input", in}, {"output", out}, {"interpolation", "LINEAR"}};
  nlohmann::json channel = {{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}};
  nlohmann::json animation;
  animation["samplers"] = nlohmann::json::array({sampler});
  animation["channels"] = nlohmann::json::array({channel});
  f.j["animations"] = nlohmann::json::array({animation});
  GltfOptions still;
  still.shutter_open = still.shutter_close = 1.0;  // the scene as it is at t = 1
  const Scene a = load(f, "anim-still", still);
  EXPECT_TRUE(a.shapes[0].motion.empty());
  EXPECT_NEAR(a.shapes[0].world_from_object[3][0], 2.0, 1e-9);
  GltfOptions blur;
  blur.shutter_open = 0.5;
  blur.shutter_close = 1.5;
  const Scene b = load(f, "anim-blur", blur);
  ASSERT_EQ(b.shapes[0].motion.size(), 9u);
  EXPECT_NEAR(b.shapes[0].motion.front().translation.x, 1.0, 1e-6);
  EXPECT_NEAR(b.shapes[0].motion.back().translation.x, 3.0, 1e-6);
  EXPECT_DOUBLE_EQ(b.render.shutter_close, 1.5);
}

}  // namespace
}  // namespace lancer
