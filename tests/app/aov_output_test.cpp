// --aov and --alpha on the command line: the EXR channels OIDN and compositors look for, bad
// lists and outputs refused (exit 2), and AOV channels bit-identical for any threads and tiles
// (an invariance: the reference is lancer's own render with other settings).
#include "lancer/io/image_reader.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace lancer {
namespace {

using test::run_lancer;

bool has_channel(const Image& img, const std::string& name) {
  return std::find(img.channels.begin(), img.channels.end(), name) != img.channels.end();
}

TEST(AovOutput, TheChannelsAreNamedAsOidnAndOpenExrExpect) {
  const std::string dir = test::temp_dir("aov-channels");
  auto r = run_lancer("render --width 24 --height 24 --spp 2 --aov albedo,normal,depth --alpha -o " + dir + "/a.exr -o " +
                      dir + "/a.png");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Image img = read_image(dir + "/a.exr");
  for (const char* c : {"R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B", "normal.X", "normal.Y", "normal.Z", "Z"})
    EXPECT_TRUE(has_channel(img, c)) << c;
  EXPECT_FALSE(has_channel(img, "position.X"));
  EXPECT_EQ(img.metadata.at("lancer:aov"), "albedo,normal,depth,alpha");
  EXPECT_TRUE(test::file_exists(dir + "/a.png"));  // display outputs get the colour

  r = run_lancer("render --width 8 --height 8 --aov albedo,shadow -o " + dir + "/b.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--aov: unknown output \"shadow\""), std::string::npos) << r.output;
  r = run_lancer("render --width 8 --height 8 --aov normal -o " + dir + "/b.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--aov needs an .exr output"), std::string::npos) << r.output;
  EXPECT_FALSE(test::file_exists(dir + "/b.exr") || test::file_exists(dir + "/b.png"));
}

TEST(AovOutput, AovChannelsDoNotDependOnThreadsOrTiles) {
  const std::string dir = test::temp_dir("aov-threads");
  const std::string scene = std::string(LANCER_SOURCE_DIR) + "/scenes/whitted.json";
  const std::string common = " --width 40 --height 30 --spp 3 --filter mitchell --aov albedo,normal,depth,position --alpha";
  ASSERT_EQ(run_lancer("render " + scene + common + " --threads 1 --tile-size 7 -o " + dir + "/a.exr").exit_code, 0);
  ASSERT_EQ(run_lancer("render " + scene + common + " --threads 2 --tile-size 32 -o " + dir + "/b.exr").exit_code, 0);
  const Image a = read_image(dir + "/a.exr"), b = read_image(dir + "/b.exr");
  ASSERT_EQ(a.channels, b.channels);
  EXPECT_EQ(a.pixels, b.pixels);
}

}  // namespace
}  // namespace lancer
