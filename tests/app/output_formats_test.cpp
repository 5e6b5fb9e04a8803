// Output formats: every format the writer's table lists is written and reads back (linear ones
// equal to the EXR's values, display ones to the sRGB definition applied to them); 16-bit PNG
// holds 16 bits; --half stores half floats but keeps the render state exact for --resume; --alpha
// writes coverage, and PNG's straight alpha with the colour divided by it. References: the
// render's own float EXR (an invariance between files) and the sRGB curve's definition.
#include "lancer/io/image_reader.h"
#include "support/test_scenes.h"

#include <Imath/half.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace lancer {
namespace {

using test::run_lancer;

// IEC 61966-2-1
double srgb(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

int channel(const Image& img, const std::string& name) {
  const auto it = std::find(img.channels.begin(), img.channels.end(), name);
  return it == img.channels.end() ? -1 : int(it - img.channels.begin());
}

/// The largest |display value - sRGB(linear value)| over the RGB channels.
double max_srgb_error(const Image& display, const Image& linear) {
  double worst = 0.0;
  for (int y = 0; y < linear.height; ++y)
    for (int x = 0; x < linear.width; ++x)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(display.at(x, y, c)) - srgb(linear.at(x, y, c))));
  return worst;
}

const std::string sphere_scene = R"({"format": "lancer-scene/1",
  "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov_y": 30}, "render": {"width": 40, "height": 30, "spp": 8},
  "materials": {"white": {"type": "diffuse", "albedo": [0.7, 0.5, 0.3]}},
  "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 0.8, "material": "white"}],
  "lights": [{"type": "point", "position": [2, 3, 4], "intensity": 30}]})";

TEST(OutputFormats, EveryFormatInTheTableIsWrittenAndReadsBack) {
  const std::string dir = test::temp_dir("formats");
  const char* const lossless[] = {"tif", "tiff", "png", "bmp", "tga", "ppm", "pnm", "sgi", "rgb", "dpx", "iff", "rla"};
  const char* const lossy[] = {"hdr", "jpg", "jpeg", "webp", "gif", "fits"};
  std::string args = "render --width 32 --height 24 --spp 4 -o " + dir + "/ref.exr";
  for (const char* e : lossless) args += " -o " + dir + "/out." + e;
  for (const char* e : lossy) args += " -o " + dir + "/out." + e;
  const auto r = run_lancer(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Image ref = read_image(dir + "/ref.exr");
  for (const char* e : lossless) {
    const Image img = read_image(dir + "/out." + e);
    ASSERT_EQ(img.width, 32) << e;
    ASSERT_EQ(img.height, 24) << e;
    const std::string ext = e;
    if (ext == "tif" || ext == "tiff") {
      // linear 32-bit float: the EXR's values exactly
      for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x)
          for (int c = 0; c < 3; ++c) ASSERT_EQ(img.at(x, y, c), ref.at(x, y, c)) << e;
    } else {
      EXPECT_LE(max_srgb_error(img, ref), 0.5 / 255 + 1e-6) << e;  // 8 bits, rounded
    }
  }
  // RGBE keeps 8 bits of mantissa per pixel's largest channel
  const Image hdr = read_image(dir + "/out.hdr");
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 32; ++x) {
      const float m = std::max({ref.at(x, y, 0), ref.at(x, y, 1), ref.at(x, y, 2)});
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(hdr.at(x, y, c), ref.at(x, y, c), m / 128.0f + 1e-7f);
    }
  }
  for (const char* e : {"jpg", "jpeg", "webp", "gif"}) {
    const Image img = read_image(dir + "/out." + e);
    EXPECT_EQ(img.width, 32) << e;
    EXPECT_LE(max_srgb_error(img, ref), 0.25) << e;  // lossy: the same picture
  }
  // FITS holds R, G, B as planes that OpenImageIO reads back one at a time: written, float
  EXPECT_GT(std::filesystem::file_size(dir + "/out.fits"), 32u * 24u * 3u * 4u);
  // an unknown extension names what is written
  const auto bad = run_lancer("render --width 8 --height 8 -o " + dir + "/x.xyz");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find(".tif, .tiff, .hdr"), std::string::npos) << bad.output;
}

TEST(OutputFormats, SixteenBitPngHoldsSixteenBits) {
  const std::string dir = test::temp_dir("png16");
  ASSERT_EQ(run_lancer("render --width 32 --height 24 --spp 4 --bits 16 -o " + dir + "/a.exr -o " + dir + "/a16.png").exit_code, 0);
  ASSERT_EQ(run_lancer("render --width 32 --height 24 --spp 4 -o " + dir + "/a8.png").exit_code, 0);
  const Image ref = read_image(dir + "/a.exr");
  // OpenImageIO's sRGB encoding is good to about one 16-bit step; 8 bits are 128 times coarser
  EXPECT_LE(max_srgb_error(read_image(dir + "/a16.png"), ref), 1.5 / 65535);
  EXPECT_GT(max_srgb_error(read_image(dir + "/a8.png"), ref), 1.5 / 65535);  // 8 bits cannot
  // formats without 16 bits are refused before the render
  const auto r = run_lancer("render --width 8 --height 8 --bits 16 -o " + dir + "/b.jpg");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("holds 8 bits per channel"), std::string::npos) << r.output;
  EXPECT_EQ(run_lancer("render --width 8 --height 8 --bits 12 -o " + dir + "/b.png").exit_code, 2);
}

TEST(OutputFormats, HalfExrStoresHalfFloatsAndResumesExactly) {
  const std::string dir = test::temp_dir("half");
  const std::string scene = std::string(LANCER_SOURCE_DIR) + "/scenes/whitted.json";
  const std::string common = scene + " --width 40 --height 30 --sampler sobol --aov albedo,depth";
  ASSERT_EQ(run_lancer("render " + common + " --spp 4 --half -o " + dir + "/h.exr").exit_code, 0);
  ASSERT_EQ(run_lancer("render " + common + " --spp 4 -o " + dir + "/f.exr").exit_code, 0);
  const Image h = read_image(dir + "/h.exr"), f = read_image(dir + "/f.exr");
  ASSERT_EQ(h.channels, f.channels);
  bool rounded = false;
  for (size_t i = 0; i < f.pixels.size(); ++i) {
    const std::string& name = f.channels[i % f.channels.size()];
    const float expected = name.rfind("state.", 0) == 0 ? f.pixels[i] : float(half(f.pixels[i]));
    ASSERT_EQ(h.pixels[i], expected) << name;  // colour and AOVs rounded to half, the state kept
    rounded = rounded || expected != f.pixels[i];
  }
  EXPECT_TRUE(rounded);
  // the half file resumes to the straight render's state, bit for bit
  ASSERT_EQ(run_lancer("render " + common + " --spp 8 --half --resume -o " + dir + "/h.exr").exit_code, 0);
  ASSERT_EQ(run_lancer("render " + common + " --spp 8 -o " + dir + "/s.exr").exit_code, 0);
  const Image resumed = read_image(dir + "/h.exr"), straight = read_image(dir + "/s.exr");
  for (size_t i = 0; i < straight.pixels.size(); ++i) {
    const std::string& name = straight.channels[i % straight.channels.size()];
    if (name.rfind("state.", 0) == 0) ASSERT_EQ(resumed.pixels[i], straight.pixels[i]) << name;
    else ASSERT_EQ(resumed.pixels[i], float(half(straight.pixels[i]))) << name;
  }
  const auto r = run_lancer("render --width 8 --height 8 --half -o " + dir + "/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--half writes half-float EXR"), std::string::npos) << r.output;
}

TEST(OutputFormats, AlphaIsCoverageAndPngStoresItStraight) {
  const std::string dir = test::temp_dir("alpha");
  test::write_file(dir + "/s.json", sphere_scene);
  const auto r = run_lancer("render " + dir + "/s.json --alpha -o " + dir + "/a.exr -o " + dir + "/a.png -o " + dir +
                            "/a.tif -o " + dir + "/a.jpg");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("a.jpg: the jpeg format has no alpha channel"), std::string::npos) << r.output;
  // OpenImageIO associates PNG's alpha on reading; oiiotool is told not to, to see what is stored
  const auto straight = test::run_shell("oiiotool --iconfig oiio:UnassociatedAlpha 1 " + dir + "/a.png -d float -o " + dir +
                                        "/straight.exr");
  ASSERT_EQ(straight.exit_code, 0) << straight.output;
  const Image exr = read_image(dir + "/a.exr"), png = read_image(dir + "/straight.exr"), tif = read_image(dir + "/a.tif");
  const int a = channel(exr, "A");
  ASSERT_GE(a, 0);
  ASSERT_EQ(png.channel_count(), 4);
  ASSERT_EQ(tif.channel_count(), 4);
  int edges = 0;
  for (int y = 0; y < exr.height; ++y) {
    for (int x = 0; x < exr.width; ++x) {
      const float coverage = exr.at(x, y, a);
      EXPECT_EQ(tif.at(x, y, 3), coverage);  // linear TIFF: as rendered (associated with R, G, B)
      EXPECT_NEAR(png.at(x, y, 3), coverage, 0.5 / 255 + 1e-6);
      if (coverage < 0.05f) continue;
      edges += coverage < 0.95f;
      // PNG's straight alpha: the colour is the hits' mean, R / A, sRGB-encoded
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(png.at(x, y, c), srgb(exr.at(x, y, c) / coverage), 0.5 / 255 + 1e-5) << x << "," << y;
    }
  }
  EXPECT_GT(edges, 10);  // silhouette pixels, partly covered
  EXPECT_EQ(exr.at(0, 0, a), 0.0f);  // the corner sees no surface
}

}  // namespace
}  // namespace lancer
