// The regression thresholds catch real regressions: a shifted, darker, NaN-spotted or shadowless
// version of the Cornell reference each fails; the reference itself passes.
#include "lancer/compare/image_metrics.h"
#include "lancer/compare/thresholds.h"
#include "lancer/core/color.h"
#include "lancer/io/image_reader.h"

#include <gtest/gtest.h>

#include <limits>

namespace lancer {
namespace {

CompareThresholds regression_thresholds() {
  CompareThresholds t;  // the values the CTest regression tests use (tests/CMakeLists.txt)
  t.max_relmse = LANCER_REGRESSION_MAX_RELMSE;
  t.fail_threshold = LANCER_REGRESSION_FAIL_THRESHOLD;
  t.fail_percent = LANCER_REGRESSION_FAIL_PERCENT;
  return t;
}

bool fails(const Image& test, const Image& ref) {
  const CompareReport r = compare_images(test, ref, {"R", "G", "B"}, regression_thresholds().fail_threshold);
  return !threshold_violations(r, regression_thresholds()).empty();
}

class RegressionCatches : public ::testing::Test {
 protected:
  void SetUp() override { ref = read_image(std::string(LANCER_SOURCE_DIR) + "/tests/references/cornell.exr"); }
  Image ref;
};

TEST_F(RegressionCatches, ReferencePassesAgainstItself) { EXPECT_FALSE(fails(ref, ref)); }

TEST_F(RegressionCatches, OnePixelShift) {
  Image shifted = ref;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 1; x < ref.width; ++x)
      for (int c = 0; c < 3; ++c) shifted.at(x, y, c) = ref.at(x - 1, y, c);
  EXPECT_TRUE(fails(shifted, ref));
}

TEST_F(RegressionCatches, OnePercentDarker) {
  Image darker = ref;
  for (float& v : darker.pixels) v *= 0.99f;
  EXPECT_TRUE(fails(darker, ref));
}

TEST_F(RegressionCatches, OneNanPixel) {
  Image nan = ref;
  nan.at(64, 64, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(fails(nan, ref));
}

TEST_F(RegressionCatches, MissingShadow) {
  // the spheres' shadows are the black floor pixels of the lower half; light them like the floor
  Image lit = ref;
  int changed = 0;
  for (int y = ref.height / 2; y < ref.height; ++y) {
    for (int x = 0; x < ref.width; ++x) {
      if (luminance(Rgb(ref.at(x, y, 0), ref.at(x, y, 1), ref.at(x, y, 2))) > 0.0f) continue;
      for (int c = 0; c < 3; ++c) lit.at(x, y, c) = 0.3f;
      ++changed;
    }
  }
  ASSERT_GT(changed, 100);
  EXPECT_TRUE(fails(lit, ref));
}

}  // namespace
}  // namespace lancer
