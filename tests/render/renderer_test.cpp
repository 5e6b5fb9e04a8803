// The pass loop: where passes begin and end never changes the film (bit for bit, box and wide
// filters, with variance), and a film stored after some passes and resumed gives the film of the
// straight render, AOVs included. Both are invariances: the reference is lancer's own
// single-pass render.
#include "lancer/io/scene_loader.h"
#include "lancer/render/renderer.h"

#include <gtest/gtest.h>

#include <atomic>

namespace lancer {
namespace {

Scene whitted(const std::string& filter) {
  Scene s = load_scene(std::string(LANCER_SOURCE_DIR) + "/scenes/whitted.json");
  s.render.width = 40, s.render.height = 30, s.render.spp = 7, s.render.seed = 3;
  s.render.filter = filter;
  s.commit();
  return s;
}

RenderOptions options_for(const Scene& s, int pass_spp, int tile, int threads) {
  RenderOptions o = render_options_for(s.render);
  o.pass_spp = pass_spp;
  o.tile_size = tile;
  o.threads = threads;
  o.track_variance = true;
  o.aovs = aov::all;  // the AOV sums follow the same order as the colour's
  return o;
}

TEST(Renderer, PassBoundariesDoNotChangeTheFilm) {
  for (const char* filter : {"box", "gaussian"}) {
    const Scene s = whitted(filter);
    const Image one_pass = render_image(s, options_for(s, 7, 16, 2)).film.to_state_image();
    // growing passes (1, 2, 4, ... as timing allows), passes of 1 and of 3 samples, other tiles
    for (const auto& [pass, tile, threads] : {std::tuple{0, 16, 2}, {1, 16, 2}, {3, 5, 1}, {2, 64, 2}}) {
      const RenderOutput out = render_image(s, options_for(s, pass, tile, threads));
      EXPECT_EQ(out.spp_done, 7);
      EXPECT_EQ(out.film.to_state_image().pixels, one_pass.pixels) << filter << " passes of " << pass << ", tiles " << tile;
    }
  }
}

TEST(Renderer, GrowingPassesStartAtOneSample) {
  const Scene s = whitted("box");
  RenderOptions o = options_for(s, 0, 16, 2);
  o.pass_seconds = 1e3;  // no time cap: 1, 2, 4 samples
  std::vector<int> done;
  o.on_pass = [&](const Film&, int spp) { done.push_back(spp); };
  render_image(s, o);
  EXPECT_EQ(done, (std::vector<int>{1, 3, 7}));
}

TEST(Renderer, AStoredFilmResumesToTheStraightRender) {
  for (const char* filter : {"box", "mitchell"}) {
    const Scene s = whitted(filter);
    const Image straight = render_image(s, options_for(s, 0, 16, 2)).film.to_state_image();
    // stop after 3 samples per pixel, store the film as an image (what an EXR holds), resume
    std::atomic<int> stop{0};
    RenderOptions first = options_for(s, 1, 16, 2);
    first.stop = &stop;
    first.on_pass = [&](const Film&, int spp) {
      if (spp == 3) stop = 1;
    };
    const RenderOutput part = render_image(s, first);
    ASSERT_EQ(part.spp_done, 3);
    Film restored;
    ASSERT_TRUE(Film::from_state(part.film.to_state_image(), restored));
    RenderOptions rest = options_for(s, 0, 7, 1);
    rest.resume_film = &restored;
    rest.resume_spp = part.spp_done;
    const RenderOutput resumed = render_image(s, rest);
    EXPECT_EQ(resumed.spp_done, 7);
    EXPECT_EQ(resumed.film.to_state_image().pixels, straight.pixels) << filter;
  }
}

TEST(Renderer, ProgressEndsWithTheFractionDone) {
  const Scene s = whitted("box");
  std::atomic<int> stop{0};
  RenderOptions o = options_for(s, 2, 16, 2);
  o.stop = &stop;
  o.on_pass = [&](const Film&, int spp) {
    if (spp >= 4) stop = 1;
  };
  double last = -1.0;
  o.progress = [&](double f) { last = f; };
  const RenderOutput out = render_image(s, o);
  EXPECT_EQ(out.spp_done, 4);
  EXPECT_DOUBLE_EQ(last, 4.0 / 7.0);
}

}  // namespace
}  // namespace lancer
