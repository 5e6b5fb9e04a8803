// lancer's EXR reader and writer (OpenEXR) against OpenImageIO itself, which wrote and read
// lancer's EXRs before: files either one writes read the same through both.
#include "lancer/io/image_reader.h"
#include "lancer/io/image_writer.h"
#include "support/test_scenes.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

namespace lancer {
namespace {

/// What OpenImageIO reads, as the reader lancer had before (first subimage, float pixels).
Image read_with_oiio(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width, img.height = spec.height, img.x = spec.x, img.y = spec.y;
  img.full_width = spec.full_width, img.full_height = spec.full_height;
  img.channels = spec.channelnames;
  img.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data()));
  for (const auto& p : spec.extra_attribs) img.metadata[p.name().string()] = p.get_string();
  return img;
}

bool is_number(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

/// Same windows, channels, bit-identical pixels, and the same attributes; OpenImageIO prints
/// floats with 6 digits ("%g") where lancer keeps all, and adds oiio:* attributes of its own.
void expect_same(const Image& lancer_read, const Image& oiio_read, const std::string& what) {
  EXPECT_EQ(lancer_read.width, oiio_read.width) << what;
  EXPECT_EQ(lancer_read.height, oiio_read.height) << what;
  EXPECT_EQ(lancer_read.x, oiio_read.x) << what;
  EXPECT_EQ(lancer_read.y, oiio_read.y) << what;
  EXPECT_EQ(lancer_read.full_width, oiio_read.full_width) << what;
  EXPECT_EQ(lancer_read.full_height, oiio_read.full_height) << what;
  EXPECT_EQ(lancer_read.channels, oiio_read.channels) << what;
  ASSERT_EQ(lancer_read.pixels.size(), oiio_read.pixels.size()) << what;
  EXPECT_EQ(std::memcmp(lancer_read.pixels.data(), oiio_read.pixels.data(), lancer_read.pixels.size() * sizeof(float)), 0) << what;
  for (const auto& [key, value] : oiio_read.metadata) {
    if (key.rfind("oiio:", 0) == 0) continue;
    const auto it = lancer_read.metadata.find(key);
    ASSERT_NE(it, lancer_read.metadata.end()) << what << ": no " << key;
    double a = 0, b = 0;
    if (it->second != value && is_number(it->second, a) && is_number(value, b)) {
      EXPECT_NEAR(a, b, 5e-6 * std::abs(b)) << what << ": " << key;
    } else {
      EXPECT_EQ(it->second, value) << what << ": " << key;
    }
  }
  for (const auto& [key, value] : lancer_read.metadata) EXPECT_TRUE(oiio_read.metadata.count(key)) << what << ": extra " << key;
}

Image random_image(int w, int h, std::vector<std::string> channels) {
  Image img;
  img.width = w, img.height = h, img.channels = std::move(channels);
  std::mt19937 rng(11);
  std::normal_distribution<float> n(0.5f, 2.0f);
  for (size_t i = 0; i < size_t(w) * h * img.channels.size(); ++i) img.pixels.push_back(n(rng));
  return img;
}

TEST(OiioInterop, ExrWrittenByLancerReadsTheSameThroughOpenImageIo) {
  const std::string dir = test::temp_dir("oiio-interop-write");
  Image img = random_image(9, 7, {"R", "G", "B", "variance.R", "variance.G", "variance.B", "state.sumsq.R.hi", "state.count"});
  img.x = 4, img.y = 1, img.full_width = 30, img.full_height = 12;
  write_image(dir + "/l.exr", img, {{"lancer:spp", 16}, {"lancer:ray_epsilon", 0.25f}, {"lancer:scene", std::string("x.json")}}, 0.0f);
  const Image ours = read_image(dir + "/l.exr"), theirs = read_with_oiio(dir + "/l.exr");
  expect_same(ours, theirs, "l.exr");
  EXPECT_EQ(theirs.metadata.at("compression"), "zip");
  EXPECT_EQ(theirs.metadata.at("lancer:spp"), "16");
  EXPECT_EQ(theirs.metadata.at("lancer:ray_epsilon"), "0.25");
}

TEST(OiioInterop, ExrWrittenByOpenImageIoReadsTheSameThroughLancer) {
  const std::string dir = test::temp_dir("oiio-interop-read");
  const Image img = random_image(40, 37, {"B", "A", "G", "R", "Z", "P.X", "P.Y", "extra"});
  struct Case {
    const char* name;
    OIIO::TypeDesc type;
    const char* compression;
    int tile;  // 0: scanlines
  };
  // scanline files go through OpenEXR's C core, tiled and DWA ones through Imf::InputFile
  for (const Case& c : {Case{"piz-half", OIIO::TypeDesc::HALF, "piz", 0}, Case{"zip-float", OIIO::TypeDesc::FLOAT, "zip", 0},
                        Case{"dwaa-float", OIIO::TypeDesc::FLOAT, "dwaa", 0}, Case{"tiled-half", OIIO::TypeDesc::HALF, "zip", 16}}) {
    OIIO::ImageSpec spec(img.width, img.height, img.channel_count(), c.type);
    spec.channelnames = img.channels;
    spec.x = 2, spec.y = 3, spec.full_width = 50, spec.full_height = 45;
    spec.tile_width = spec.tile_height = c.tile;
    spec.attribute("compression", c.compression);
    spec.attribute("lancer:spp", 4);
    spec.attribute("lancer:filter_radius", 1.5f);
    spec.attribute("lancer:sampler", "sobol");
    spec.attribute("ImageDescription", "a note");
    const std::string path = dir + "/" + c.name + ".exr";
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data()) && out->close());
    const Image ours = read_image(path), theirs = read_with_oiio(path);
    expect_same(ours, theirs, c.name);
    EXPECT_EQ(ours.metadata.at("compression"), c.compression);
    EXPECT_EQ(ours.metadata.at("ImageDescription"), "a note");
  }
}

TEST(OiioInterop, ReferenceImagesReadTheSameThroughBoth) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(LANCER_SOURCE_DIR) + "/tests/references")) {
    if (e.path().extension() != ".exr") continue;
    expect_same(read_image(e.path().string()), read_with_oiio(e.path().string()), e.path().filename().string());
    ++n;
  }
  EXPECT_GT(n, 5);
}

}  // namespace
}  // namespace lancer
