// --resume that continues: a finished render taken to a higher --spp equals the straight render
// of that spp, bit for bit (the reference is lancer's straight render: an invariance); the scene
// is matched by canonical path and content, not by how its path is spelled.
#include "lancer/io/image_reader.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace lancer {
namespace {

using test::run_lancer;

const std::string small = " --width 48 --height 36 --threads 2";

TEST(Resume, AFinishedRenderGoesOnToAHigherSppBitIdentically) {
  const std::string dir = test::temp_dir("resume-more");
  const std::string scene = std::string(LANCER_SOURCE_DIR) + "/scenes/whitted.json";
  // sobol and independent samples do not depend on the spp: the 4 done are the first of 12;
  // a wide filter, the variance channels and the AOVs too
  for (const std::string extra : {" --sampler sobol", " --sampler independent --filter gaussian --variance",
                                  " --sampler sobol --filter tent --aov albedo,normal,depth,position --alpha"}) {
    const std::string out = dir + "/more.exr", straight = dir + "/straight.exr";
    std::filesystem::remove(out);
    ASSERT_EQ(run_lancer("render " + scene + small + extra + " --spp 4 -o " + out).exit_code, 0);
    const auto r = run_lancer("render " + scene + small + extra + " --spp 12 --resume -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("resuming " + out + " at 4 of 12 spp"), std::string::npos) << r.output;
    ASSERT_EQ(run_lancer("render " + scene + small + extra + " --spp 12 -o " + straight).exit_code, 0);
    const Image a = read_image(out), b = read_image(straight);
    EXPECT_EQ(a.metadata.at("lancer:spp"), "12");
    EXPECT_EQ(a.channels, b.channels);
    EXPECT_EQ(a.pixels, b.pixels) << extra;
    // and once more, from 12 to 20
    ASSERT_EQ(run_lancer("render " + scene + small + extra + " --spp 20 --resume -o " + out).exit_code, 0);
    ASSERT_EQ(run_lancer("render " + scene + small + extra + " --spp 20 -o " + straight).exit_code, 0);
    EXPECT_EQ(read_image(out).pixels, read_image(straight).pixels) << extra;
  }
}

TEST(Resume, TheStratifiedSamplerStartsOverAndStillEqualsTheStraightRender) {
  // stratified and regular lay their pattern over the whole spp: 4 spp are not the first 4 of
  // 12, so lancer renders 12 from the start and says so
  const std::string dir = test::temp_dir("resume-strat");
  const std::string out = dir + "/s.exr", straight = dir + "/straight.exr", strat = small + " --sampler stratified";
  ASSERT_EQ(run_lancer("render" + strat + " --spp 4 -o " + out).exit_code, 0);
  const auto r = run_lancer("render" + strat + " --spp 12 --resume -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("starting over"), std::string::npos) << r.output;
  ASSERT_EQ(run_lancer("render" + strat + " --spp 12 -o " + straight).exit_code, 0);
  EXPECT_EQ(read_image(out).pixels, read_image(straight).pixels);
}

TEST(Resume, NothingToDoWhenTheFileHoldsEnough) {
  const std::string dir = test::temp_dir("resume-done");
  const std::string out = dir + "/d.exr";
  ASSERT_EQ(run_lancer("render" + small + " --spp 8 --sampler sobol -o " + out).exit_code, 0);
  const auto before = std::filesystem::last_write_time(out);
  auto r = run_lancer("render" + small + " --spp 8 --sampler sobol --resume -o " + out);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("is complete (8 spp): nothing to resume"), std::string::npos) << r.output;
  r = run_lancer("render" + small + " --spp 4 --sampler sobol --resume -o " + out);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("already holds 8 spp"), std::string::npos) << r.output;
  EXPECT_EQ(std::filesystem::last_write_time(out), before);
  EXPECT_EQ(read_image(out).metadata.at("lancer:spp"), "8");
}

TEST(Resume, TheSceneIsMatchedByCanonicalPathAndContent) {
  const std::string dir = test::temp_dir("resume-path");
  std::filesystem::copy_file(std::string(LANCER_SOURCE_DIR) + "/scenes/whitted.json", dir + "/w.json");
  // first spelled relative to the scene's folder, then absolute with a detour
  const std::string detour = dir + "/../" + std::filesystem::path(dir).filename().string() + "/./w.json";
  ASSERT_EQ(test::run_shell("cd " + dir + " && LANCER render w.json" + small + " --spp 4 --sampler sobol -o out.exr").exit_code, 0);
  auto r = run_lancer("render " + detour + small + " --spp 8 --sampler sobol --resume -o " + dir + "/out.exr");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resuming"), std::string::npos) << r.output;
  // other settings are refused by name
  r = run_lancer("render " + dir + "/w.json" + small + " --spp 12 --sampler sobol --seed 5 --resume -o " + dir + "/out.exr");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lancer:seed"), std::string::npos) << r.output;
  r = run_lancer("render " + dir + "/w.json" + small + " --spp 12 --sampler sobol --aov depth --resume -o " + dir + "/out.exr");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lancer:aov"), std::string::npos) << r.output;
  r = run_lancer("render " + dir + "/w.json" + small + " --spp 12 --sampler sobol --env 0.2 --resume -o " + dir + "/out.exr");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lancer:environment"), std::string::npos) << r.output;
  // the same path with other content is another scene
  test::write_file(dir + "/w.json", test::run_shell("cat " + dir + "/w.json").output + "\n");
  r = run_lancer("render " + dir + "/w.json" + small + " --spp 12 --sampler sobol --resume -o " + dir + "/out.exr");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lancer:scene_hash"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace lancer
