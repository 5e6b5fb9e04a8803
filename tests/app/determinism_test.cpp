// Same scene, seed and spp give bit-identical EXR pixels for 1 and 2 threads and any tile size.
#include "lancer/io/image_reader.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

namespace lancer {
namespace {

TEST(Determinism, ExrPixelsBitIdenticalAcrossThreadsAndTiles) {
  const std::string dir = test::temp_dir("determinism");
  const std::string scene = std::string(LANCER_SOURCE_DIR) + "/scenes/whitted.json";
  const std::string common = " --width 80 --height 60 --spp 4 --seed 11";
  // camera rays in 16-ray packets (the default) or one by one give the same pixels for static scenes
  const char* variants[] = {"--threads 1 --tile-size 16", "--threads 2 --tile-size 16", "--threads 2 --tile-size 5",
                            "--threads 2 --tile-size 64", "--threads 2 --no-packets"};
  std::vector<Image> images;
  for (size_t i = 0; i < std::size(variants); ++i) {
    const std::string out = dir + "/v" + std::to_string(i) + ".exr";
    ASSERT_EQ(test::run_lancer("render " + scene + common + " " + variants[i] + " -o " + out).exit_code, 0);
    images.push_back(read_image(out));
  }
  for (size_t i = 1; i < images.size(); ++i) EXPECT_EQ(images[i].pixels, images[0].pixels) << variants[i];
}

}  // namespace
}  // namespace lancer
