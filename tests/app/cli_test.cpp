// The lancer executable: exit codes, messages, and no output file when the input is bad.
#include "lancer/io/image_reader.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace lancer {
namespace {

using test::run_lancer;

const std::string good_scene = R"({"format": "lancer-scene/1",
  "camera": {"position": [0, 1, 3], "look_at": [0, 1, 0]},
  "render": {"width": 16, "height": 16, "spp": 1},
  "materials": {"white": {"type": "diffuse"}, "glass": {"type": "dielectric", "ior": IOR}},
  "shapes": [{"type": "sphere", "center": [0, 1, 0], "radius": 0.5, "material": "MATERIAL"}
             SHAPES],
  "lights": [{"type": "point", "position": [0, 3, 2], "intensity": 5}]})";

std::string scene_text(const std::string& material, const std::string& ior = "1.5", const std::string& shapes = "") {
  std::string s = good_scene;
  s.replace(s.find("IOR"), 3, ior);
  s.replace(s.find("MATERIAL"), 8, material);
  s.replace(s.find("SHAPES"), 6, shapes);
  return s;
}

struct BadInput {
  const char* name;
  std::string scene;
  std::string extra_args;
  std::string message;
};

TEST(Cli, BadInputsExitWithCode2AndNameTheProblemAndWriteNothing) {
  const std::string dir = test::temp_dir("cli");
  const BadInput cases[] = {
      {"syntax", "{\"format\": \"lancer-scene/1\",\n \"camera\": [}", "", "JSON syntax error at line 2"},
      {"material", scene_text("glas"), "", "shapes[0].material: unknown material \"glas\""},
      {"ior", scene_text("glass", "-1.5"), "", "materials.glass.ior: must be > 0, got -1.5"},
      {"obj", scene_text("white", "1.5", R"(, {"type": "mesh", "file": "missing.obj", "material": "white"})"), "",
       "shapes[1].file: OBJ file"},
      {"zero_width", scene_text("white"), "--width 0", "--width"},
      {"zero_height_in_file", scene_text("white").replace(scene_text("white").find("\"height\": 16"), 12, "\"height\": 0"), "",
       "render.height: 0 is out of range"},
  };
  for (const BadInput& c : cases) {
    const std::string scene = dir + "/" + c.name + ".json";
    const std::string out = dir + "/" + c.name + ".exr";
    test::write_file(scene, c.scene);
    const auto r = run_lancer("render " + scene + " -o " + out + " " + c.extra_args);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find("error: "), std::string::npos) << c.name;
    EXPECT_FALSE(test::file_exists(out)) << c.name;
  }
}

TEST(Cli, RendersAGoodSceneToExrWithMetadataAndSummary) {
  const std::string dir = test::temp_dir("cli-good");
  test::write_file(dir + "/s.json", scene_text("glass"));
  const auto r = run_lancer("render " + dir + "/s.json -o " + dir + "/s.exr -o " + dir + "/s.png --seed 7");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("16x16, 1 spp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Mrays/s"), std::string::npos);
  const Image exr = read_image(dir + "/s.exr");
  EXPECT_EQ(exr.width, 16);
  EXPECT_EQ(exr.metadata.at("lancer:seed"), "7");
  EXPECT_EQ(exr.metadata.at("lancer:spp"), "1");
  EXPECT_EQ(exr.metadata.at("lancer:max_depth"), "8");
  EXPECT_EQ(exr.metadata.at("compression"), "zip");
  EXPECT_NE(exr.metadata.at("lancer:scene").find("s.json"), std::string::npos);
  EXPECT_TRUE(exr.metadata.count("lancer:render_time"));
  EXPECT_EQ(read_image(dir + "/s.png").width, 16);
}

TEST(Cli, UnknownOptionAndExtensionAreUsageErrors) {
  EXPECT_EQ(run_lancer("render --no-such-option").exit_code, 2);
  const auto r = run_lancer("render -o /tmp/x.bmpx");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unsupported output extension"), std::string::npos) << r.output;
  EXPECT_EQ(run_lancer("render -o /nonexistent-folder/x.exr").exit_code, 2);
  EXPECT_EQ(run_lancer("render /nonexistent.json -o /tmp/x.exr").exit_code, 2);
}

TEST(Cli, VersionHelpAndInfo) {
  const auto v = run_lancer("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("lancer 0."), std::string::npos);
  EXPECT_EQ(run_lancer("--help").exit_code, 0);
  const auto info = run_lancer("info");
  EXPECT_EQ(info.exit_code, 0);
  EXPECT_NE(info.output.find("triangles:  10"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("2 spheres"), std::string::npos) << info.output;
}

}  // namespace
}  // namespace lancer

namespace lancer {
namespace {

TEST(Cli, ResourceLimitsFailEarlyWithAMessage) {
  const std::string dir = test::temp_dir("limits");
  // 32768 x 32768 with variance: a film of tens of GiB
  auto r = test::run_lancer("render --width 32768 --height 32768 --variance -o " + dir + "/huge.exr");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("more than this machine's"), std::string::npos) << r.output;
  r = test::run_lancer("render --spp 1048576 --light-samples 4096 -o " + dir + "/many.exr");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("2^32 samples per pixel"), std::string::npos) << r.output;
  EXPECT_EQ(run_lancer("render --max-depth 100001 -o " + dir + "/deep.exr").exit_code, 2);
  EXPECT_FALSE(test::file_exists(dir + "/huge.exr"));
}

TEST(Cli, AFailedRenderNeverTruncatesAnExistingOutput) {
  const std::string dir = test::temp_dir("keep");
  ASSERT_EQ(run_lancer("render --width 8 --height 8 -o " + dir + "/keep.exr").exit_code, 0);
  const auto before = std::filesystem::file_size(dir + "/keep.exr");
  test::write_file(dir + "/bad.json", "{ nope");
  EXPECT_EQ(run_lancer("render " + dir + "/bad.json -o " + dir + "/keep.exr").exit_code, 2);
  EXPECT_EQ(std::filesystem::file_size(dir + "/keep.exr"), before);
  // an output folder that cannot hold files (a file in its place) is a clear error
  test::write_file(dir + "/notadir", "x");
  const auto r = run_lancer("render -o " + dir + "/notadir/out.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lancer
