// Reconstruction filters: their shapes, and images that do not depend on the tile size (no seams).
#include "lancer/io/scene_json.h"
#include "lancer/render/filter.h"
#include "lancer/render/renderer.h"

#include <gtest/gtest.h>

namespace lancer {
namespace {

TEST(Filter, ShapesAndSupport) {
  const PixelFilter box{FilterKind::Box, 0.5f}, tent{FilterKind::Tent, 1.0f};
  const PixelFilter gauss{FilterKind::Gaussian, 1.5f}, mitchell{FilterKind::Mitchell, 2.0f};
  EXPECT_EQ(box.eval(0.5f, 0.0f), 1.0f);   // the support is (-r, r]
  EXPECT_EQ(box.eval(-0.5f, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(tent.eval(0.5f, 0.0f), 0.5f);
  EXPECT_EQ(tent.eval(1.0f, 1.0f), 0.0f);
  EXPECT_GT(gauss.eval(0.0f, 0.0f), gauss.eval(0.7f, 0.0f));
  EXPECT_EQ(gauss.eval(1.5f, 0.0f), 0.0f);
  EXPECT_NEAR(mitchell.eval_1d(0.0f), 16.0f / 18.0f, 1e-6f);  // (6 - 2B) / 6 with B = 1/3
  EXPECT_LT(mitchell.eval_1d(1.5f), 0.0f);                     // the negative lobe
  // Mitchell-Netravali reproduces constants: sum of 1D weights at unit spacing is 1
  for (float off : {0.0f, 0.25f, 0.5f}) {
    float sum = 0.0f;
    for (int i = -3; i <= 3; ++i) sum += mitchell.eval_1d(float(i) + off);
    EXPECT_NEAR(sum, 8.0f / 9.0f + 1.0f / 9.0f, 1e-5f);
  }
}

TEST(Filter, WideFiltersGiveTheSameImageForTinyAndLargeTiles) {
  for (FilterKind kind : {FilterKind::Tent, FilterKind::Gaussian, FilterKind::Mitchell}) {
    Scene scene = default_scene();
    scene.render.width = 48;
    scene.render.height = 40;
    scene.render.spp = 4;
    scene.commit();
    RenderOptions o = render_options_for(scene.render);
    o.filter = {kind, default_filter_radius(kind)};
    o.tile_size = 3;
    const std::vector<float> small = render_image(scene, o).film.rgb();
    o.tile_size = 64;
    o.threads = 1;
    const std::vector<float> large = render_image(scene, o).film.rgb();
    EXPECT_EQ(small, large) << filter_name(kind);
  }
}

}  // namespace
}  // namespace lancer
