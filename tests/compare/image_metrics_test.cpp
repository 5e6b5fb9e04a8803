// Comparison figures on images with known differences, and the errors for mismatched inputs.
#include "lancer/compare/image_metrics.h"
#include "lancer/compare/thresholds.h"
#include "lancer/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lancer {
namespace {

Image constant(int w, int h, float v, std::vector<std::string> channels = {"R", "G", "B"}) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = std::move(channels);
  img.pixels.assign(size_t(w) * h * img.channels.size(), v);
  return img;
}

TEST(ImageMetrics, KnownDifferences) {
  const Image ref = constant(10, 10, 0.5f);
  Image test = ref;
  test.at(3, 7, 1) = 0.9f;  // one value off by 0.4
  const CompareReport r = compare_images(test, ref, {"R", "G", "B"}, 0.1);
  EXPECT_NEAR(r.overall.mae, 0.4 / 300.0, 1e-7);
  EXPECT_NEAR(r.overall.rmse, std::sqrt(0.16 / 300.0), 1e-7);
  EXPECT_NEAR(r.overall.relmse, 0.16 / (0.25 + 0.01) / 300.0, 1e-7);
  EXPECT_NEAR(r.overall.max_error, 0.4, 1e-6);
  EXPECT_EQ(r.overall.max_x, 3);
  EXPECT_EQ(r.overall.max_y, 7);
  EXPECT_EQ(r.overall.max_channel, "G");
  EXPECT_EQ(r.overall.over_threshold, 1u);
  EXPECT_NEAR(r.overall.over_percent, 1.0, 1e-9);
  EXPECT_NEAR(r.overall.psnr, 20.0 * std::log10(1.0 / r.overall.rmse), 1e-9);
  EXPECT_EQ(r.channels[0].max_error, 0.0);
  EXPECT_NEAR(r.channels[1].rmse, std::sqrt(0.16 / 100.0), 1e-7);
}

TEST(ImageMetrics, NonFiniteValuesAreCountedAndFail) {
  const Image ref = constant(4, 4, 0.2f);
  Image test = ref;
  test.at(1, 1, 0) = std::numeric_limits<float>::quiet_NaN();
  test.at(2, 2, 2) = std::numeric_limits<float>::infinity();
  const CompareReport r = compare_images(test, ref, {"R", "G", "B"}, 0.05);
  EXPECT_EQ(r.overall.nonfinite_test, 2u);
  EXPECT_EQ(r.overall.nonfinite_reference, 0u);
  EXPECT_TRUE(std::isfinite(r.overall.rmse));
  EXPECT_EQ(threshold_violations(r, {}).size(), 1u);
}

TEST(ImageMetrics, ChannelsMatchedByNameAndMismatchesAreErrors) {
  Image a = constant(2, 2, 0.0f, {"B", "G", "R"});
  a.at(0, 0, 0) = 1.0f;  // B
  Image b = constant(2, 2, 0.0f, {"R", "G", "B"});
  b.at(0, 0, 2) = 1.0f;  // B
  const auto channels = channels_to_compare(a, b, {});
  EXPECT_EQ(compare_images(a, b, channels, 0.1).overall.max_error, 0.0);

  const Image rgba = constant(2, 2, 0.0f, {"R", "G", "B", "A"});
  EXPECT_THROW(channels_to_compare(rgba, b, {}), UsageError);
  EXPECT_EQ(channels_to_compare(rgba, b, {"R", "G"}).size(), 2u);
  EXPECT_THROW(channels_to_compare(a, b, {"Z"}), UsageError);
  const Image with_variance = constant(2, 2, 0.0f, {"R", "G", "B", "variance.R", "variance.G", "variance.B"});
  EXPECT_EQ(channels_to_compare(with_variance, b, {}).size(), 3u);  // auxiliary layers are not compared by default
  EXPECT_THROW(compare_images(constant(3, 2, 0.0f), b, {"R"}, 0.1), UsageError);
}

TEST(ImageMetrics, ThresholdsEachProduceAViolation) {
  const Image ref = constant(10, 10, 0.5f);
  Image test = ref;
  for (float& v : test.pixels) v = 0.55f;
  const CompareReport r = compare_images(test, ref, {"R", "G", "B"}, 0.01);
  CompareThresholds t;
  t.max_mae = 0.01;
  t.max_rmse = 0.01;
  t.max_relmse = 1e-4;
  t.max_error = 0.01;
  t.fail_percent = 50.0;
  EXPECT_EQ(threshold_violations(r, t).size(), 5u);
  t = {};
  t.max_rmse = 0.1;
  EXPECT_TRUE(threshold_violations(r, t).empty());
}

}  // namespace
}  // namespace lancer
