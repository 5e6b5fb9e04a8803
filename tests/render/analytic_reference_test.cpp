// The analytic reference of `lancer bench` against the renderer itself: the two must converge to
// the same image (this checks Lambert's formula, the point-light term and area-light sampling).
#include "lancer/compare/image_metrics.h"
#include "lancer/io/scene_loader.h"
#include "lancer/render/analytic_reference.h"
#include "lancer/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

Scene lambert_plane(int size) {
  Scene scene = load_scene(std::string(LANCER_SOURCE_DIR) + "/scenes/bench/lambert-plane.json");
  scene.render.width = scene.render.height = size;
  scene.commit();
  return scene;
}

double relmse_at(Scene& scene, const Image& reference, int spp, LightSampling strategy, const char* sampler = nullptr) {
  scene.render.spp = spp;
  if (sampler) scene.render.sampler = sampler;
  scene.render.light_sampling = strategy;
  const RenderOutput out = render_image(scene, render_options_for(scene.render));
  return compare_images(out.film.to_image(), reference, {"R", "G", "B"}, 0.1).overall.relmse;
}

TEST(AnalyticReference, RendersConvergeToTheClosedFormWithBothLightSamplingStrategies) {
  Scene scene = lambert_plane(48);
  std::string why_not;
  const std::optional<Image> exact = analytic_reference(scene, why_not);
  ASSERT_TRUE(exact) << why_not;
  for (LightSampling strategy : {LightSampling::Area, LightSampling::SolidAngle}) {
    const double e4 = relmse_at(scene, *exact, 4, strategy), e256 = relmse_at(scene, *exact, 256, strategy);
    // unbiased: 64 times the samples, at least ~64 times less error (stratification does better)
    EXPECT_LT(e256, e4 / 40.0) << light_sampling_name(strategy);
    EXPECT_LT(e256, 2e-5) << light_sampling_name(strategy);
  }
}

TEST(AnalyticReference, ZSobolAndAutoLightSamplingConvergeToTheClosedForm) {
  Scene scene = lambert_plane(48);
  std::string why_not;
  const std::optional<Image> exact = analytic_reference(scene, why_not);
  ASSERT_TRUE(exact) << why_not;
  for (const char* sampler : {"zsobol", "stratified"}) {
    for (LightSampling strategy : {LightSampling::Auto, LightSampling::Area, LightSampling::SolidAngle}) {
      if (std::string(sampler) == "stratified" && strategy != LightSampling::Auto) continue;  // the test above
      const double e4 = relmse_at(scene, *exact, 4, strategy, sampler), e256 = relmse_at(scene, *exact, 256, strategy, sampler);
      EXPECT_LT(e256, e4 / 40.0) << sampler << " " << light_sampling_name(strategy);
      EXPECT_LT(e256, 2e-5) << sampler << " " << light_sampling_name(strategy);
    }
  }
}

TEST(AnalyticReference, PolygonIrradianceOfASquareOverheadMatchesTheFormFactor) {
  // unit radiance, a 2x2 square at height 1 centred above x: four corner-aligned 1x1 rectangles,
  // each with the differential-area form factor (Howell's catalogue, B-3)
  // F = 1/(2 pi) [a/sqrt(1+a^2) atan(b/sqrt(1+a^2)) + b/sqrt(1+b^2) atan(a/sqrt(1+b^2))], a = b = 1
  const DVec3 square[4] = {{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}};
  const double e = polygon_irradiance(square, 4, DVec3(0.0), DVec3(0, 1, 0), 1.0);
  const double f_quarter = (2.0 / std::sqrt(2.0) * std::atan(1.0 / std::sqrt(2.0))) / (2.0 * M_PI);
  EXPECT_NEAR(e / M_PI, 4.0 * f_quarter, 1e-12);
}

TEST(AnalyticReference, RefusesScenesItCannotSolveAndSaysWhy) {
  Scene cornell = load_scene(std::string(LANCER_SOURCE_DIR) + "/scenes/cornell.json");
  cornell.render.width = cornell.render.height = 8;
  cornell.commit();
  std::string why_not;
  EXPECT_FALSE(analytic_reference(cornell, why_not));
  EXPECT_NE(why_not.find("not a plain diffuse"), std::string::npos) << why_not;
}

}  // namespace
}  // namespace lancer
