// Noise-aware comparison: Student's t and binomial tails, and on real renders: different seeds
// pass, a 2 % brighter light at the same sample count fails.
#include "lancer/compare/welch_test.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace lancer {
namespace {

TEST(WelchTest, StudentTTwoSidedPValues) {
  EXPECT_NEAR(student_t_two_sided_p(0.0, 10.0), 1.0, 1e-12);
  EXPECT_NEAR(student_t_two_sided_p(2.0, 10.0), 0.073388, 1e-5);   // tables: t = 2, 10 dof
  EXPECT_NEAR(student_t_two_sided_p(-2.228, 10.0), 0.05, 1e-4);    // the 5 % critical value
  EXPECT_NEAR(student_t_two_sided_p(1.96, 1e6), 0.05, 1e-4);       // normal limit
}

TEST(WelchTest, BinomialCriticalCount) {
  // 1000 tests at alpha 0.01: mean 10, sd ~3.1; 1e-3 tail starts near 21
  const size_t k = binomial_critical_count(1000, 0.01, 1e-3);
  EXPECT_GE(k, 19u);
  EXPECT_LE(k, 23u);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(WelchTest, DifferentSeedsPassAndTwoPercentBiasFails) {
  const std::string dir = test::temp_dir("welch");
  const std::string base = std::string(LANCER_SOURCE_DIR) + "/scenes/cornell.json";
  std::string bright = read_text(base);
  const std::string from = "\"intensity\": [3, 3, 3]";
  ASSERT_NE(bright.find(from), std::string::npos);
  bright.replace(bright.find(from), from.size(), "\"intensity\": [3.06, 3.06, 3.06]");
  test::write_file(dir + "/bright.json", bright);
  const std::string common = " --width 96 --height 96 --spp 16 --variance --sampler independent";
  ASSERT_EQ(test::run_lancer("render " + base + common + " --seed 1 -o " + dir + "/a.exr").exit_code, 0);
  ASSERT_EQ(test::run_lancer("render " + base + common + " --seed 2 -o " + dir + "/b.exr").exit_code, 0);
  ASSERT_EQ(test::run_lancer("render " + dir + "/bright.json" + common + " --seed 3 -o " + dir + "/c.exr").exit_code, 0);
  const auto same = test::run_lancer("compare " + dir + "/a.exr " + dir + "/b.exr --noise-aware");
  EXPECT_EQ(same.exit_code, 0) << same.output;
  const auto biased = test::run_lancer("compare " + dir + "/c.exr " + dir + "/a.exr --noise-aware");
  EXPECT_EQ(biased.exit_code, 1) << biased.output;
  EXPECT_NE(biased.output.find("bias detected"), std::string::npos);
}

/// An image of n x n pixels of value v with variance-of-the-mean var, rendered with spp samples.
Image flat_image(int n, float v, float var, int spp) {
  Image img;
  img.width = img.height = n;
  img.channels = {"R", "variance.R"};
  img.metadata["lancer:spp"] = std::to_string(spp);
  for (int i = 0; i < n * n; ++i) {
    img.pixels.push_back(v);
    img.pixels.push_back(var);
  }
  return img;
}

TEST(WelchTest, FloatRoundingIsNotBias) {
  // a constant background seen by two renders: zero (or float-noise) variance, means a few ulps
  // apart (float32 sums of different sample counts); found by the Mitsuba cross-check, where two
  // correct lancer renders failed in their background blocks
  const float v = 0.7310f, ulps = std::nextafter(std::nextafter(std::nextafter(v, 1.0f), 1.0f), 1.0f);
  NoiseAwareOptions options;
  for (const float var : {0.0f, 1e-20f}) {
    const NoiseAwareResult r = noise_aware_compare(flat_image(32, ulps, var, 1000), flat_image(32, v, var, 256), {"R"}, options);
    EXPECT_EQ(r.rejected, 0u) << "variance " << var;
    EXPECT_TRUE(r.passed);
  }
  // a real difference in a zero-variance block is still bias
  const NoiseAwareResult off = noise_aware_compare(flat_image(32, v * 1.001f, 0.0f, 1000), flat_image(32, v, 0.0f, 256), {"R"}, options);
  EXPECT_EQ(off.rejected, off.tests);
  EXPECT_FALSE(off.passed);
}

}  // namespace
}  // namespace lancer
