// Split renders: tiles and crops merge into exactly the full-frame image (2, 3 and 7 pieces, odd
// sizes); merge rejects gaps, overlaps and pieces of different renders.
#include "lancer/io/image_reader.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

namespace lancer {
namespace {

TEST(SplitMerge, TilesMergeBitIdenticallyIntoTheFullFrame) {
  const std::string dir = test::temp_dir("split");
  const std::string scene = std::string(LANCER_SOURCE_DIR) + "/scenes/penumbra.json";
  const std::string common = " --width 67 --height 45 --spp 2 --seed 3 --filter gaussian ";
  ASSERT_EQ(test::run_lancer("render " + scene + common + "-o " + dir + "/full.exr").exit_code, 0);
  const Image full = read_image(dir + "/full.exr");
  for (int n : {2, 3, 7}) {
    std::string pieces;
    for (int i = 0; i < n; ++i) {
      const std::string piece = dir + "/t" + std::to_string(n) + "_" + std::to_string(i) + ".exr";
      const auto r = test::run_lancer("render " + scene + common + "--tile " + std::to_string(i) + "/" + std::to_string(n) + " -o " + piece);
      ASSERT_EQ(r.exit_code, 0) << r.output;
      pieces += " " + piece;
    }
    const std::string merged = dir + "/merged" + std::to_string(n) + ".exr";
    const auto m = test::run_lancer("merge" + pieces + " -o " + merged);
    ASSERT_EQ(m.exit_code, 0) << m.output;
    const Image img = read_image(merged);
    EXPECT_EQ(img.width, 67);
    EXPECT_EQ(img.pixels, full.pixels) << n << " pieces";
  }
  // two crops side by side
  ASSERT_EQ(test::run_lancer("render " + scene + common + "--crop 0,30,0,45 -o " + dir + "/c0.exr").exit_code, 0);
  ASSERT_EQ(test::run_lancer("render " + scene + common + "--crop 30,67,0,45 -o " + dir + "/c1.exr").exit_code, 0);
  const Image c1 = read_image(dir + "/c1.exr");
  EXPECT_EQ(c1.x, 30);
  EXPECT_EQ(c1.width, 37);
  EXPECT_EQ(c1.full_width, 67);
  ASSERT_EQ(test::run_lancer("merge " + dir + "/c0.exr " + dir + "/c1.exr -o " + dir + "/cm.exr").exit_code, 0);
  EXPECT_EQ(read_image(dir + "/cm.exr").pixels, full.pixels);

  // gaps, overlaps and mismatched renders are errors that name the problem
  const auto gap = test::run_lancer("merge " + dir + "/t3_0.exr " + dir + "/t3_2.exr -o " + dir + "/bad.exr");
  EXPECT_EQ(gap.exit_code, 2);
  EXPECT_NE(gap.output.find("gap"), std::string::npos) << gap.output;
  const auto overlap = test::run_lancer("merge " + dir + "/t2_0.exr " + dir + "/t3_0.exr " + dir + "/t2_1.exr -o " + dir + "/bad.exr");
  EXPECT_EQ(overlap.exit_code, 2);
  EXPECT_NE(overlap.output.find("overlap"), std::string::npos) << overlap.output;
  ASSERT_EQ(test::run_lancer("render " + scene + " --width 67 --height 45 --spp 2 --seed 4 --filter gaussian --tile 1/2 -o " + dir + "/other.exr").exit_code, 0);
  const auto mismatch = test::run_lancer("merge " + dir + "/t2_0.exr " + dir + "/other.exr -o " + dir + "/bad.exr");
  EXPECT_EQ(mismatch.exit_code, 2);
  EXPECT_NE(mismatch.output.find("lancer:seed"), std::string::npos) << mismatch.output;
  EXPECT_FALSE(test::file_exists(dir + "/bad.exr"));
}

TEST(SplitMerge, FramesRenderTheSceneAtTheirTime) {
  const std::string dir = test::temp_dir("frames");
  const std::string scene = std::string(LANCER_SOURCE_DIR) + "/scenes/motion.json";
  const auto r = test::run_lancer("render " + scene + " --width 40 --height 30 --spp 1 --fps 50 --frames 0-2 -o " + dir + "/f.%04d.exr --progress json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"progress\": 1.0"), std::string::npos) << r.output;
  const Image f0 = read_image(dir + "/f.0000.exr"), f2 = read_image(dir + "/f.0002.exr");
  EXPECT_EQ(f0.metadata.at("lancer:shutter"), "-0.02,0.02");  // the scene's 0.04 s shutter, centred on t = 0
  EXPECT_EQ(f2.metadata.at("lancer:shutter"), "0.02,0.06");
  EXPECT_NE(f0.pixels, f2.pixels);  // things moved
}

}  // namespace
}  // namespace lancer
