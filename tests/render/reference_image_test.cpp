// The default scene against its committed reference, and determinism across thread counts.
#include "lancer/io/image_reader.h"
#include "lancer/io/scene_json.h"
#include "lancer/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lancer {
namespace {

RenderOutput render_default(int threads, int size, int tile_size = 16) {
  Scene scene = default_scene();
  scene.render.width = scene.render.height = size;
  scene.commit();
  RenderOptions options;
  options.threads = threads;
  options.tile_size = tile_size;
  return render_image(scene, options);
}

// tests/references/cornell.exr: the default scene at 128x128, 16 spp, seed 0, rendered by
// `lancer render --width 128 --height 128 -o tests/references/cornell.exr`. The render is
// deterministic, so the tolerance only absorbs compiler/libm differences in the last bits.
TEST(ReferenceImage, DefaultSceneMatchesReference) {
  const Image ref = read_image(std::string(LANCER_SOURCE_DIR) + "/tests/references/cornell.exr");
  ASSERT_EQ(ref.width, 128);
  ASSERT_EQ(ref.channel_count(), 3);
  const RenderOutput out = render_default(0, 128);
  double sq = 0.0, max_err = 0.0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      const Rgb p = out.film.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const double e = double(p[c]) - ref.at(x, y, c);
        sq += e * e;
        max_err = std::max(max_err, std::abs(e));
      }
    }
  }
  const double rmse = std::sqrt(sq / (128.0 * 128.0 * 3.0));
  EXPECT_LT(rmse, 1e-4);
  EXPECT_LT(max_err, 1e-2);
  EXPECT_EQ(out.counts.nonfinite_samples, 0u);
}

TEST(ReferenceImage, BitIdenticalForOneAndTwoThreadsAndAnyTileSize) {
  const RenderOutput a = render_default(1, 64, 16);
  const RenderOutput b = render_default(2, 64, 16);
  const RenderOutput c = render_default(2, 64, 7);
  EXPECT_EQ(a.film.rgb(), b.film.rgb());
  EXPECT_EQ(a.film.rgb(), c.film.rgb());
  EXPECT_EQ(a.counts.total(), b.counts.total());
}

}  // namespace
}  // namespace lancer
