// Environment images from files: EXR through OpenEXR, Radiance .hdr (and every other format)
// through the OpenImageIO module; texels in file order (row 0 at the zenith), R, G, B by name.
#include "lancer/core/error.h"
#include "lancer/io/environment_loader.h"
#include "lancer/io/image_writer.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

/// A flat (not run-length encoded) Radiance RGBE file of 2 x 3 pixels, top row first: pixel
/// (x, y) holds mantissas (64 + 16y + 8x, 32, 128) and exponent 129.
std::string hdr_file_2x3() {
  std::string s = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 3 +X 2\n";
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 2; ++x) s += {char(64 + 16 * y + 8 * x), char(32), char(128), char(129)};
  }
  return s;
}

// Independent of lancer: the Radiance format's definition, value = mantissa * 2^(exponent - 136)
// (Walter's rgbe.c; Ward's original adds half a step, 1/256 of 128, within the tolerance).
TEST(EnvironmentFile, HdrTexelsAreTheRgbeValuesInFileOrder) {
  const std::string dir = test::temp_dir("env-hdr");
  test::write_file(dir + "/sky.hdr", hdr_file_2x3());
  const Environment env = load_environment_image(dir + "/sky.hdr");
  ASSERT_EQ(env.width, 2);
  ASSERT_EQ(env.height, 3);
  const double step = std::ldexp(1.0, 129 - 136);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 2; ++x) {
      const Rgb t = env.texels[size_t(y * 2 + x)];
      EXPECT_NEAR(t.r, (64 + 16 * y + 8 * x) * step, 0.5 * step) << x << ", " << y;
      EXPECT_NEAR(t.g, 32 * step, 0.5 * step) << x << ", " << y;
      EXPECT_NEAR(t.b, 128 * step, 0.5 * step) << x << ", " << y;
    }
  }
}

// Round trip through lancer's EXR writer and reader (those are checked against OpenImageIO in
// tests/oiio/): the loader takes R, G, B by name, whatever their order and the other channels.
TEST(EnvironmentFile, ExrTexelsComeFromTheChannelsNamedRgb) {
  const std::string dir = test::temp_dir("env-exr");
  Image img;
  img.width = 4, img.height = 3, img.channels = {"A", "B", "G", "R"};
  for (int i = 0; i < 12; ++i) img.pixels.insert(img.pixels.end(), {9.0f, 0.25f * float(i), 2.0f, float(i)});
  write_image(dir + "/sky.exr", img, {}, 0.0f);
  const Environment env = load_environment_image(dir + "/sky.exr");
  ASSERT_EQ(env.width, 4);
  ASSERT_EQ(env.height, 3);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(env.texels[size_t(i)].r, float(i)) << i;
    EXPECT_EQ(env.texels[size_t(i)].g, 2.0f) << i;
    EXPECT_EQ(env.texels[size_t(i)].b, 0.25f * float(i)) << i;
  }
}

TEST(EnvironmentFile, BadImagesAreUsageErrorsNamingTheFile) {
  const std::string dir = test::temp_dir("env-bad");
  test::write_file(dir + "/text.hdr", "not an image");
  EXPECT_THROW(load_environment_image(dir + "/text.hdr"), UsageError);
  Image tiny;
  tiny.width = 2, tiny.height = 2, tiny.channels = {"R", "G", "B"}, tiny.pixels.assign(12, 1.0f);
  write_image(dir + "/tiny.exr", tiny, {}, 0.0f);
  try {
    load_environment_image(dir + "/tiny.exr");
    FAIL() << "no exception";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/tiny.exr: an environment image needs"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lancer
