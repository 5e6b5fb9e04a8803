// Command-line habits from pbrt, Mitsuba and Blender: --width/--height keep the aspect ratio,
// --scale, camera and --set overrides (each equal, bit for bit, to editing the scene file: an
// invariance), --quiet/--verbose, --version, help that points at the subcommand, --camera
// checked on every kind of scene, and `lancer info` listing cameras, scenes and extensions.
#include "lancer/io/image_reader.h"
#include "support/gltf_fixture.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

using test::run_lancer;

bool has(const test::RunResult& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

std::string scene_json(const std::string& camera, const std::string& ior = "1.5") {
  return R"({"format": "lancer-scene/1", "camera": )" + camera + R"(,
    "render": {"width": 40, "height": 20, "spp": 2},
    "materials": {"white": {"type": "diffuse"}, "glass": {"type": "dielectric", "ior": )" + ior + R"(}},
    "shapes": [{"type": "sphere", "center": [0, 1, 0], "radius": 0.5, "material": "glass"},
               {"type": "sphere", "center": [0, -100, 0], "radius": 100, "material": "white"}],
    "lights": [{"type": "point", "position": [0, 3, 2], "intensity": 5}]})";
}

const std::string camera_a = R"({"position": [0, 1, 3], "look_at": [0, 1, 0]})";
const std::string camera_b = R"({"position": [1, 2, 4], "look_at": [0, 0.5, 0], "up": [0, 1, 0.1], "fov_y": 30})";

std::pair<int, int> size_of(const std::string& path) {
  const Image img = read_image(path);
  return {img.width, img.height};
}

TEST(CliHabits, WidthOrHeightAloneKeepsTheAspectRatioAndScaleMultiplies) {
  const std::string dir = test::temp_dir("aspect");
  test::write_file(dir + "/s.json", scene_json(camera_a));  // 40 x 20
  const std::pair<const char*, std::pair<int, int>> cases[] = {
      {"--width 16", {16, 8}}, {"--height 5", {10, 5}}, {"--scale 0.5", {20, 10}},
      {"--width 16 --scale 0.5", {8, 4}}, {"--width 16 --height 16", {16, 16}}, {"--scale 2", {80, 40}}};
  for (const auto& [args, size] : cases) {
    ASSERT_EQ(run_lancer("render " + dir + "/s.json " + args + " -o " + dir + "/o.exr").exit_code, 0) << args;
    EXPECT_EQ(size_of(dir + "/o.exr"), size) << args;
  }
  EXPECT_EQ(run_lancer("render " + dir + "/s.json --width 30000 --scale 2 -o " + dir + "/o.exr").exit_code, 2);
}

TEST(CliHabits, CameraOverridesEqualEditingTheScene) {
  const std::string dir = test::temp_dir("camera");
  test::write_file(dir + "/a.json", scene_json(camera_a));
  test::write_file(dir + "/b.json", scene_json(camera_b));
  ASSERT_EQ(run_lancer("render " + dir + "/b.json -o " + dir + "/b.exr").exit_code, 0);
  const auto r = run_lancer("render " + dir + "/a.json --look-from 1,2,4 --look-at 0,0.5,0 --up 0,1,0.1 --fov 30 -o " + dir + "/a.exr");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_image(dir + "/a.exr").pixels, read_image(dir + "/b.exr").pixels);
  EXPECT_EQ(run_lancer("render " + dir + "/a.json --look-from 0,1,0 -o " + dir + "/x.exr").exit_code, 2);  // at look_at
  EXPECT_EQ(run_lancer("render " + dir + "/a.json --up 0,0,-1 --look-at 0,1,-1 --look-from 0,1,1 -o " + dir + "/x.exr").exit_code, 2);
  EXPECT_EQ(run_lancer("render " + dir + "/a.json --fov 180 -o " + dir + "/x.exr").exit_code, 2);
  EXPECT_EQ(run_lancer("render " + dir + "/a.json --look-at 1,2 -o " + dir + "/x.exr").exit_code, 2);
}

TEST(CliHabits, SplitDepthIsARenderSettingThatResumeAndTheFileKeep) {
  const std::string dir = test::temp_dir("split");
  const std::string scene = std::string(LANCER_SOURCE_DIR) + "/scenes/whitted.json", small = " --width 24 --height 24 --spp 2";
  auto r = run_lancer("render " + scene + small + " --split-depth 1 -o " + dir + "/a.exr");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Image a = read_image(dir + "/a.exr");
  EXPECT_EQ(a.metadata.at("lancer:split_depth"), "1");
  ASSERT_EQ(run_lancer("render " + scene + small + " --set render.split_depth=1 -o " + dir + "/b.exr").exit_code, 0);
  EXPECT_EQ(a.pixels, read_image(dir + "/b.exr").pixels);
  ASSERT_EQ(run_lancer("render " + scene + small + " -o " + dir + "/c.exr").exit_code, 0);
  EXPECT_EQ(read_image(dir + "/c.exr").metadata.at("lancer:split_depth"), "100000");
  EXPECT_NE(a.pixels, read_image(dir + "/c.exr").pixels);  // the glass spheres chose one lobe
  // a different split depth is a different render: resume refuses to mix them
  r = run_lancer("render " + scene + " --width 24 --height 24 --spp 4 --resume -o " + dir + "/a.exr");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "lancer:split_depth")) << r.output;
  for (const std::string bad : {" --split-depth -1", " --set render.split_depth=-1", " --set render.split_depth=100001"}) {
    r = run_lancer("render " + scene + small + bad + " -o " + dir + "/bad.exr");
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_TRUE(has(r, "split")) << bad << ": " << r.output;
    EXPECT_FALSE(test::file_exists(dir + "/bad.exr"));
  }
}

TEST(CliHabits, SetOverridesEqualEditingTheSceneAndNameBadKeys) {
  const std::string dir = test::temp_dir("set");
  test::write_file(dir + "/a.json", scene_json(camera_a));
  test::write_file(dir + "/water.json", scene_json(camera_a, "1.33"));
  ASSERT_EQ(run_lancer("render " + dir + "/water.json -o " + dir + "/water.exr").exit_code, 0);
  auto r = run_lancer("render " + dir + "/a.json --set materials.glass.ior=1.33 --set render.max_depth=4 -o " + dir + "/set.exr");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Image set = read_image(dir + "/set.exr");
  EXPECT_EQ(set.metadata.at("lancer:max_depth"), "4");
  ASSERT_EQ(run_lancer("render " + dir + "/water.json --max-depth 4 -o " + dir + "/water.exr").exit_code, 0);
  EXPECT_EQ(set.pixels, read_image(dir + "/water.exr").pixels);
  EXPECT_EQ(run_lancer("render " + dir + "/a.json --set shapes[1].radius=50 --set shapes.0.center=[0,1.2,0] -o " + dir + "/x.exr").exit_code, 0);
  // the built-in scene is a native scene too
  EXPECT_EQ(run_lancer("render --width 8 --height 8 --set render.spp=1 -o " + dir + "/x.exr").exit_code, 0);
  const struct {
    std::string set, message;
  } bad[] = {
      {"render.max_deph=4", "render.max_deph: unknown key"},
      {"materials.glas.ior=1.2", "has no \"glas\" (it has: glass, white)"},
      {"materials.glass.ior=-1", "materials.glass.ior: must be > 0"},
      {"shapes[7].radius=1", "has 2 elements"},
      {"render.max_depth", "expected KEY.PATH=VALUE"},
      {"camera.fov_y=wide", "camera.fov_y"},
  };
  for (const auto& c : bad) {
    r = run_lancer("render " + dir + "/a.json --set " + c.set + " -o " + dir + "/bad.exr");
    EXPECT_EQ(r.exit_code, 2) << c.set << ": " << r.output;
    EXPECT_TRUE(has(r, c.message)) << c.set << ": " << r.output;
    EXPECT_TRUE(has(r, "--set")) << c.set << ": " << r.output;
    EXPECT_FALSE(test::file_exists(dir + "/bad.exr"));
  }
  r = run_lancer("render " + std::string(LANCER_SOURCE_DIR) + "/scenes/textured.gltf --set render.spp=1 -o " + dir + "/bad.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r, "glTF file")) << r.output;
}

TEST(CliHabits, QuietVerboseAndVersion) {
  const std::string dir = test::temp_dir("quiet");
  auto r = run_lancer("render --width 8 --height 8 --quiet -o " + dir + "/q.exr");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, "");
  r = run_lancer("render --width 8 --height 8 -v -o " + dir + "/v.exr");
  EXPECT_TRUE(has(r, "passes in")) << r.output;
  EXPECT_TRUE(has(r, "camera perspective")) << r.output;
  r = run_lancer("--version");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* part : {"lancer 0.", "(commit ", "Embree 3.", "OpenEXR 3.", "OpenImageIO 2.", "TBB 20", "tinygltf 2."})
    EXPECT_TRUE(has(r, part)) << part << " in " << r.output;
}

TEST(CliHabits, ErrorsPointAtTheSubcommandsHelpWhichShowsNoFlagDefaults) {
  EXPECT_TRUE(has(run_lancer("render --no-such-option"), "Run 'lancer render --help'"));
  EXPECT_TRUE(has(run_lancer("compare only-one.exr"), "Run 'lancer compare --help'"));
  EXPECT_TRUE(has(run_lancer("render -o /tmp/x.bmpx"), "Run 'lancer render --help'"));
  EXPECT_TRUE(has(run_lancer("--no-such-option"), "Run 'lancer --help'"));
  for (const char* sub : {"render", "compare", "info", "merge", "bench"}) {
    const auto r = run_lancer(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_FALSE(has(r, "{false}") || has(r, "{true}")) << sub << ":\n" << r.output;
  }
}

/// A glTF file with two cameras (one placed by a node), two scenes and an unsupported extension.
std::string two_camera_gltf() {
  test::GltfFixture g;
  const std::vector<float> tri = {-1, 0, 0, 1, 0, 0, 0, 1, 0};
  const int mesh = g.triangle_mesh(tri);
  g.j["cameras"] = {{{"name", "Front"}, {"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.1}}}},
                    {{"name", "Top"}, {"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}};
  g.root({{"mesh", mesh}});
  g.root({{"camera", 0}, {"translation", {0, 0.3, 3}}});
  g.j["scenes"].push_back({{"name", "empty"}, {"nodes", nlohmann::json::array()}});
  g.j["extensionsUsed"] = {"KHR_lights_punctual", "EXT_made_up"};
  return g.text();
}

TEST(CliHabits, CameraChoicesAreCheckedOnEveryKindOfScene) {
  const std::string dir = test::temp_dir("camera-choice");
  test::write_file(dir + "/two.gltf", two_camera_gltf());
  EXPECT_EQ(run_lancer("render " + dir + "/two.gltf --camera Front --width 8 --height 8 -o " + dir + "/f.exr").exit_code, 0);
  auto r = run_lancer("render " + dir + "/two.gltf --camera 5 --width 8 --height 8 -o " + dir + "/f.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r, "cameras: 0 \"Front\", 1 \"Top\"")) << r.output;
  // a native scene has one camera: --camera 1 is an error, no longer silently ignored
  r = run_lancer("render --camera 1 --width 8 --height 8 -o " + dir + "/n.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r, "one camera")) << r.output;
  EXPECT_EQ(run_lancer("render --scene 1 --width 8 --height 8 -o " + dir + "/n.exr").exit_code, 2);
  EXPECT_EQ(run_lancer("render --camera 0 --width 8 --height 8 -o " + dir + "/n.exr").exit_code, 0);
}

TEST(CliHabits, InfoListsCamerasScenesAndExtensions) {
  const std::string dir = test::temp_dir("info");
  test::write_file(dir + "/two.gltf", two_camera_gltf());
  auto r = run_lancer("info " + dir + "/two.gltf");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* part : {"cameras:    2", "0: \"Front\" perspective 34.38 deg, node 1", "1: \"Top\" orthographic, placed by no node",
                           "scenes:     2 (rendered by default: 0)", "1: \"empty\" 0 root nodes",
                           "extensions: used KHR_lights_punctual; ignored EXT_made_up; required none"})
    EXPECT_TRUE(has(r, part)) << part << " in\n" << r.output;
  r = run_lancer("info");
  EXPECT_TRUE(has(r, "cameras:    1 (native scene)")) << r.output;
  EXPECT_TRUE(has(r, "scenes:     1")) << r.output;
}

// Closed form: a point light of 4 (in the file's units) 2 above a Lambert quad of albedo 0.5 gives,
// at the foot of the light, L = 0.5 / pi x I / 2^2 with I = 4 / lumens-per-watt W/sr.
TEST(CliHabits, LumensPerWattReadsGltfLightsAsTheViewersDo) {
  const std::string dir = test::temp_dir("lumens");
  test::GltfFixture f;
  f.j["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}, {"metallicFactor", 0.0}}},
                              {"extensions", {{"KHR_materials_specular", {{"specularFactor", 0.0}}}}}});
  f.root({{"mesh", f.quad_mesh({}, 0)}});
  f.j["cameras"].push_back({{"type", "perspective"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.1}}}});
  f.root({{"camera", 0}, {"translation", {0, 0, 3}}});
  f.j["extensions"]["KHR_lights_punctual"]["lights"].push_back({{"type", "point"}, {"intensity", 4.0}});
  f.root({{"translation", {0, 0, 2}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  test::write_file(dir + "/lamp.gltf", f.text());
  const std::string base = "render " + dir + "/lamp.gltf --width 33 --height 33 --spp 4 --progress none ";
  const auto centre = [&](const std::string& extra, const std::string& name) {
    const auto r = run_lancer(base + extra + " -o " + dir + "/" + name);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Image img = read_image(dir + "/" + name);
    return img.at(16, 16, 0);
  };
  EXPECT_NEAR(centre("--lumens-per-watt 1", "one.exr"), 0.5 / M_PI * 4.0 / 4.0, 1e-3);
  EXPECT_NEAR(centre("", "default.exr"), 0.5 / M_PI * 4.0 / 683.0 / 4.0, 1e-5);
  const auto bad = run_lancer(base + "--lumens-per-watt 0 -o " + dir + "/bad.exr");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(has(bad, "--lumens-per-watt")) << bad.output;
}

}  // namespace
}  // namespace lancer
