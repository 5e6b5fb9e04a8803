// Outputs and exit codes that tell the truth: output paths refused before any work, non-finite
// numbers refused, `lancer compare` strict without limits and warning on mixed encodings, and
// a scene without lights rendered with a warning.
#include "lancer/io/image_reader.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace lancer {
namespace {

using test::run_lancer;

bool has(const test::RunResult& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

TEST(Outputs, BadOutputPathsAreRefusedBeforeRendering) {
  const std::string dir = test::temp_dir("outputs");
  std::filesystem::create_directories(dir + "/folder");
  test::write_file(dir + "/file", "x");
  struct Case {
    std::string output, message;
  } cases[] = {
      {dir + "/folder", "is a folder"},
      {dir + "/folder/", "is a folder"},
      {dir + "/missing/out.exr", "does not exist"},
      {dir + "/file/out.exr", "does not exist"},
      {dir + "/out.bmpx", "unsupported output extension"},
  };
  for (const Case& c : cases) {
    // a render that would take minutes: refused at once, before the scene is even loaded
    const auto r = run_lancer("render --spp 100000 -o " + dir + "/ok.exr -o " + c.output);
    EXPECT_EQ(r.exit_code, 2) << c.output << ": " << r.output;
    EXPECT_TRUE(has(r, c.message)) << c.output << ": " << r.output;
    EXPECT_TRUE(has(r, c.output)) << "the message names the path: " << r.output;
    EXPECT_FALSE(has(r, "spp, load+build")) << "rendered: " << r.output;
    EXPECT_FALSE(test::file_exists(dir + "/ok.exr"));
  }
  // compare --diff and merge -o are checked before anything is read
  EXPECT_TRUE(has(run_lancer("compare a.exr b.exr --diff " + dir + "/folder"), "is a folder"));
  EXPECT_TRUE(has(run_lancer("merge a.exr -o " + dir + "/folder"), "is a folder"));
}

TEST(Outputs, AnUnwritableFolderIsRefused) {
  const std::string dir = test::temp_dir("outputs-ro") + "/ro";
  std::filesystem::create_directories(dir);
  std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  if (::access(dir.c_str(), W_OK) == 0) GTEST_SKIP() << "running as root: every folder is writable";
  const auto r = run_lancer("render -o " + dir + "/out.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r, "is not writable")) << r.output;
}

TEST(Outputs, NonFiniteNumbersAreBadArguments) {
  const std::string dir = test::temp_dir("nonfinite");
  for (const std::string opt : {"--exposure nan", "--exposure inf", "--ray-epsilon inf", "--fov nan", "--scale nan",
                                "--filter-radius nan", "--aperture inf", "--focus-distance nan", "--shutter 0,nan",
                                "--look-from 0,nan,1", "--time inf", "--fps nan", "--grace nan", "--max-rmse nan",
                                "--fail-threshold inf", "--env-scale nan", "--env-rotate inf"}) {
    const auto r = run_lancer("render --width 8 --height 8 " + opt + " -o " + dir + "/x.png");
    EXPECT_EQ(r.exit_code, 2) << opt << ": " << r.output;
    EXPECT_TRUE(has(r, "not a finite number")) << opt << ": " << r.output;
    EXPECT_FALSE(test::file_exists(dir + "/x.png")) << opt;
  }
  EXPECT_EQ(run_lancer("compare a.exr b.exr --max-error nan").exit_code, 2);
  const auto r = run_lancer("render --width 8 --height 8 --env 1,nan,1 -o " + dir + "/x.png");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r, "radiance must be finite")) << r.output;
}

TEST(Outputs, CompareWithoutLimitsIsStrictLikeIdiff) {
  const std::string dir = test::temp_dir("compare-strict");
  const std::string a = dir + "/a.exr", b = dir + "/b.exr", c = dir + "/c.exr";
  ASSERT_EQ(run_lancer("render --width 32 --height 32 --spp 2 -o " + a).exit_code, 0);
  ASSERT_EQ(run_lancer("render --width 32 --height 32 --spp 2 -o " + c).exit_code, 0);
  // grossly different: no specular bounces at all
  ASSERT_EQ(run_lancer("render --width 32 --height 32 --spp 2 --max-depth 0 -o " + b).exit_code, 0);
  auto r = run_lancer("compare " + a + " " + b);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(has(r, "no limits given")) << r.output;
  EXPECT_TRUE(has(r, "FAIL: pixels over threshold")) << r.output;
  EXPECT_EQ(run_lancer("compare " + a + " " + c).exit_code, 0);  // the same render
  EXPECT_EQ(run_lancer("compare " + a + " " + b + " --fail-percent 100").exit_code, 0);
  EXPECT_EQ(run_lancer("compare " + a + " " + b + " --fail-threshold 100").exit_code, 0);
  EXPECT_EQ(run_lancer("compare " + a + " " + b + " --max-rmse 10").exit_code, 0);  // a limit given: that limit
  r = run_lancer("compare " + a + " " + b + " --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r, "\"default_limits\": true")) << r.output;
}

TEST(Outputs, CompareWarnsWhenOneImageIsDisplayEncoded) {
  const std::string dir = test::temp_dir("compare-srgb");
  ASSERT_EQ(run_lancer("render --width 16 --height 16 -o " + dir + "/a.exr -o " + dir + "/a.png").exit_code, 0);
  auto r = run_lancer("compare " + dir + "/a.png " + dir + "/a.exr --fail-percent 100");
  EXPECT_TRUE(has(r, "warning: " + dir + "/a.png is display-encoded (sRGB) and " + dir + "/a.exr is linear")) << r.output;
  r = run_lancer("compare " + dir + "/a.exr " + dir + "/a.exr");
  EXPECT_FALSE(has(r, "display-encoded")) << r.output;
  EXPECT_EQ(r.exit_code, 0);
}

TEST(Outputs, ASceneWithoutLightsRendersWithAWarning) {
  const std::string dir = test::temp_dir("nolights");
  test::write_file(dir + "/dark.json", R"({"format": "lancer-scene/1",
    "camera": {"position": [0, 1, 3], "look_at": [0, 1, 0]}, "render": {"width": 8, "height": 8, "spp": 1},
    "materials": {"white": {"type": "diffuse"}},
    "shapes": [{"type": "sphere", "center": [0, 1, 0], "radius": 0.5, "material": "white"}]})");
  const auto r = run_lancer("render " + dir + "/dark.json -o " + dir + "/dark.exr");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(has(r, "warning: " + dir + "/dark.json has no lights and no emissive surfaces")) << r.output;
  EXPECT_TRUE(test::file_exists(dir + "/dark.exr"));
  const auto env = run_lancer("render " + dir + "/dark.json --env 0.5 -o " + dir + "/sky.exr");
  EXPECT_EQ(env.exit_code, 0) << env.output;
  EXPECT_FALSE(has(env, "no lights")) << "an environment lights the scene: " << env.output;
  EXPECT_FALSE(has(run_lancer("render --width 8 --height 8 -o " + dir + "/lit.exr"), "no lights")) << "the Cornell box has a light";
}

}  // namespace
}  // namespace lancer
