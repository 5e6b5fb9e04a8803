// Image files: EXR round trips through OpenEXR (pixels, channels, windows, metadata), PNG/JPEG
// through the OpenImageIO module, and what a failed write or a bad file does.
#include "lancer/core/error.h"
#include "lancer/io/image_reader.h"
#include "lancer/io/image_writer.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

namespace lancer {
namespace {

Image random_image(int w, int h, std::vector<std::string> channels, uint32_t seed) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = std::move(channels);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-2.0f, 8.0f);
  for (size_t i = 0; i < size_t(w) * h * img.channels.size(); ++i) img.pixels.push_back(u(rng));
  img.pixels[0] = std::numeric_limits<float>::denorm_min();
  img.pixels[1] = 1e30f;
  return img;
}

float channel_at(const Image& img, int x, int y, const std::string& name) {
  const auto it = std::find(img.channels.begin(), img.channels.end(), name);
  return img.at(x, y, int(it - img.channels.begin()));
}

// Round trip: what is written is read back exactly (float pixels are not converted).
TEST(ImageIo, ExrRoundTripKeepsPixelsWindowsChannelsAndMetadata) {
  const std::string dir = test::temp_dir("image-io-exr");
  Image img = random_image(8, 5, {"R", "G", "B", "variance.R", "variance.G", "variance.B", "state.weight"}, 3);
  img.x = 3, img.y = 2, img.full_width = 20, img.full_height = 10;  // a crop of a 20x10 image
  const ImageMetadata meta = {{"lancer:seed", 7}, {"lancer:filter_radius", 0.1f}, {"lancer:render_time", 1.2345678f},
                              {"lancer:scene", std::string("scenes/a b.json")}};
  write_image(dir + "/a.exr", img, meta, 0.0f);
  const Image back = read_image(dir + "/a.exr");
  EXPECT_EQ(back.width, 8);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.x, 3);
  EXPECT_EQ(back.y, 2);
  EXPECT_EQ(back.full_width, 20);
  EXPECT_EQ(back.full_height, 10);
  // OpenImageIO's order: layers by name ("" < "state." < "variance."), R, G, B first within each
  const std::vector<std::string> order = {"R", "G", "B", "state.weight", "variance.R", "variance.G", "variance.B"};
  ASSERT_EQ(back.channels, order);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 8; ++x)
      for (const auto& c : order) EXPECT_EQ(channel_at(back, x, y, c), channel_at(img, x, y, c)) << c << " at " << x << "," << y;
  EXPECT_EQ(back.metadata.at("lancer:seed"), "7");
  EXPECT_EQ(back.metadata.at("lancer:filter_radius"), "0.1");
  EXPECT_EQ(std::stof(back.metadata.at("lancer:render_time")), 1.2345678f);  // floats as round-trip text
  EXPECT_EQ(back.metadata.at("lancer:scene"), "scenes/a b.json");
  EXPECT_EQ(back.metadata.at("compression"), "zip");
  EXPECT_EQ(back.metadata.at("Software"), "lancer");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "a temporary file was left behind";
}

// Independent of lancer: OpenImageIO's documented canonical order (exrinput.cpp).
TEST(ImageIo, ExrChannelsComeInOpenImageIoOrder) {
  const std::string dir = test::temp_dir("image-io-order");
  const Image img = random_image(3, 2, {"Z", "foo", "A", "B", "G", "R", "N.Z", "N.Y", "N.X", "N.R"}, 5);
  write_image(dir + "/o.exr", img, {}, 0.0f);
  const Image back = read_image(dir + "/o.exr");
  const std::vector<std::string> expected = {"R", "G", "B", "A", "Z", "foo", "N.R", "N.X", "N.Y", "N.Z"};
  EXPECT_EQ(back.channels, expected);
  EXPECT_EQ(channel_at(back, 2, 1, "N.X"), channel_at(img, 2, 1, "N.X"));
}

// Checked against IEEE half precision: exact for 0.5, 2048, -3; 0.1 rounded within 2^-11.
TEST(ImageIo, HalfExrStoresHalfPrecision) {
  const std::string dir = test::temp_dir("image-io-half");
  Image img;
  img.width = 4, img.height = 1, img.channels = {"Y"};
  img.pixels = {0.5f, 2048.0f, 0.1f, -3.0f};
  OutputFormat format = output_format_for(dir + "/h.exr", img);
  format.pixel_type = PixelType::Half;
  write_image(dir + "/h.exr", img, {}, format);
  const Image back = read_image(dir + "/h.exr");
  EXPECT_EQ(back.pixels[0], 0.5f);
  EXPECT_EQ(back.pixels[1], 2048.0f);
  EXPECT_EQ(back.pixels[3], -3.0f);
  EXPECT_NE(back.pixels[2], 0.1f);                // 0.1 has no exact half
  EXPECT_NEAR(back.pixels[2], 0.1f, 0.1f / 2048);  // half has an 11-bit significand
}

// Atomic writes: a write that fails leaves neither the target nor its temporary file.
TEST(ImageIo, FailedWritesLeaveNoFileAndNameThePath) {
  const std::string dir = test::temp_dir("image-io-fail");
  const Image img = random_image(4, 4, {"R", "G", "B"}, 1);
  OutputFormat format = output_format_for(dir + "/x.exr", img);
  format.compression = "bogus";
  try {
    write_image(dir + "/x.exr", img, {}, format);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/x.exr: cannot write image"), std::string::npos) << e.what();
  }
  format = output_format_for(dir + "/y.exr", img);
  format.channels = {"R", "nope"};
  EXPECT_THROW(write_image(dir + "/y.exr", img, {}, format), std::runtime_error);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 0);
  EXPECT_THROW(check_output_path(dir + "/missing/z.exr"), UsageError);
  EXPECT_THROW(check_output_path(dir + "/z.xyz"), UsageError);  // an extension no row has (.tif is written now)
}

TEST(ImageIo, UnreadableFilesAreUsageErrorsNamingTheFile) {
  const std::string dir = test::temp_dir("image-io-bad");
  auto message = [](const std::string& path) {
    try {
      read_image(path);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no UsageError");
  };
  EXPECT_NE(message(dir + "/none.exr").find(dir + "/none.exr: cannot read image"), std::string::npos);
  test::write_file(dir + "/trunc.exr", std::string("\x76\x2f\x31\x01", 4) + "garbage");
  EXPECT_NE(message(dir + "/trunc.exr").find(dir + "/trunc.exr: cannot read image"), std::string::npos);
  test::write_file(dir + "/text.png", "not an image");  // not EXR: goes to OpenImageIO, which rejects it
  EXPECT_NE(message(dir + "/text.png").find(dir + "/text.png: cannot read image"), std::string::npos);
}

double srgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

// Checked against the sRGB formula (IEC 61966-2-1), not against lancer.
TEST(ImageIo, PngAndJpegThroughTheModuleAreSrgbEncodedWithExposure) {
  const std::string dir = test::temp_dir("image-io-png");
  Image img;
  img.width = 32, img.height = 8, img.channels = {"R", "G", "B", "variance.R"};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 32; ++x)
      for (float v : {x / 40.0f, 0.1f, 0.7f, 9.0f}) img.pixels.push_back(v);
  write_image(dir + "/e.png", img, {{"lancer:spp", 4}}, 1.0f);  // exposure +1: x 2
  const Image png = read_image(dir + "/e.png");
  ASSERT_EQ(png.channels.size(), 3u);
  EXPECT_EQ(png.width, 32);
  for (int x = 0; x < 32; ++x) {
    const double expected = std::round(255.0 * srgb(std::min(1.0, 2.0 * x / 40.0))) / 255.0;
    EXPECT_NEAR(png.at(x, 3, 0), expected, 1.0 / 255 + 1e-6) << x;
    EXPECT_NEAR(png.at(x, 3, 2), std::round(255.0 * srgb(1.0)) / 255.0, 1e-6);  // 1.4 clamped
  }
  write_image(dir + "/e.jpg", img, {}, 0.0f, false);  // display-referred already: no sRGB curve
  const Image jpg = read_image(dir + "/e.jpg");
  ASSERT_EQ(jpg.width, 32);
  double mean_g = 0.0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 32; ++x) mean_g += jpg.at(x, y, 1) / 256.0;
  EXPECT_NEAR(mean_g, 0.1, 2.0 / 255);  // lossy, but a flat channel stays flat
}

}  // namespace
}  // namespace lancer
