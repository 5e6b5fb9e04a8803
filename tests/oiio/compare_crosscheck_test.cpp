// lancer's comparison figures against OpenImageIO's ImageBufAlgo::compare, which computed them
// before: bit-identical on random images (several batches of 4096 pixels) and on renders.
#include "compare/oiio_compare.h"
#include "lancer/io/image_reader.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace lancer {
namespace {

OIIO::ImageBuf buffer(const Image& img) {
  OIIO::ImageSpec spec(img.width, img.height, img.channel_count(), OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, img.pixels.data());
  return buf;
}

/// lancer's relMSE sum as it was computed before, one loop per channel range.
double relsum_per_roi(const Image& a, const Image& b, int c0, int c1) {
  const size_t nc = a.channels.size();
  double rel = 0.0;
  for (size_t p = 0; p < size_t(a.width) * a.height; ++p) {
    for (int c = c0; c < c1; ++c) {
      const double x = a.pixels[p * nc + c], y = b.pixels[p * nc + c];
      rel += (x - y) * (x - y) / (y * y + 0.01);
    }
  }
  return rel;
}

void expect_identical(const Image& a, const Image& b, float threshold, const std::string& what) {
  const OIIO::ImageBuf ba = buffer(a), bb = buffer(b);
  const std::vector<CompareResults> results = compare_like_oiio(a, b, threshold);
  ASSERT_EQ(results.size(), a.channels.size() + 1);
  for (int c0 = 0; c0 <= a.channel_count(); ++c0) {
    const bool all = c0 == a.channel_count();  // each channel, then all
    const int begin = all ? 0 : c0, end = all ? a.channel_count() : c0 + 1;
    OIIO::ROI roi = ba.roi();
    roi.chbegin = begin;
    roi.chend = end;
    const auto theirs = OIIO::ImageBufAlgo::compare(ba, bb, threshold, threshold, roi);
    const CompareResults& ours = results[size_t(c0)];
    const std::string at = what + " channels " + std::to_string(begin) + "-" + std::to_string(end);
    EXPECT_EQ(ours.relsum, relsum_per_roi(a, b, begin, end)) << at;
    EXPECT_EQ(ours.meanerror, theirs.meanerror) << at;
    EXPECT_EQ(ours.rms_error, theirs.rms_error) << at;
    EXPECT_EQ(ours.maxerror, theirs.maxerror) << at;
    EXPECT_EQ(ours.maxx, theirs.maxx) << at;
    EXPECT_EQ(ours.maxy, theirs.maxy) << at;
    EXPECT_EQ(ours.maxc, theirs.maxc) << at;
    EXPECT_EQ(ours.nfail, size_t(theirs.nfail)) << at;
  }
}

Image random_image(int w, int h, int nc, std::mt19937& rng) {
  Image img;
  img.width = w, img.height = h;
  for (int c = 0; c < nc; ++c) img.channels.push_back("c" + std::to_string(c));
  std::lognormal_distribution<float> v(-1.0f, 2.0f);
  for (size_t i = 0; i < size_t(w) * h * size_t(nc); ++i) img.pixels.push_back(v(rng));
  return img;
}

TEST(OiioCompare, FiguresAreBitIdenticalToImageBufAlgoCompare) {
  std::mt19937 rng(2024);
  for (const auto& [w, h] : {std::pair{37, 23}, std::pair{130, 71}, std::pair{256, 40}}) {
    const Image a = random_image(w, h, 3, rng);
    Image b = a;
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (float& x : b.pixels) {
      const float r = u(rng);
      if (r < 0.2f) continue;                                        // equal values
      if (r < 0.25f) x = std::numeric_limits<float>::denorm_min();   // tiny values
      else if (r < 0.3f) x = -x;                                      // sign flips
      else x *= 1.0f + 0.1f * (u(rng) - 0.5f);                         // noise
    }
    for (float t : {0.0f, 0.02f, 0.5f}) expect_identical(a, b, t, std::to_string(w) + "x" + std::to_string(h));
  }
}

TEST(OiioCompare, FiguresAreBitIdenticalOnRenders) {
  const std::string refs = std::string(LANCER_SOURCE_DIR) + "/tests/references/";
  Image a = read_image(refs + "cornell.exr"), b = read_image(refs + "cornell-area.exr");
  a.channels.resize(3), b.channels.resize(3);  // R, G, B (both hold only these)
  expect_identical(a, b, 0.05f, "cornell vs cornell-area");
}

}  // namespace
}  // namespace lancer
