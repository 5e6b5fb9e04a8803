// The ZSobol sampler against properties it must have by construction, none computed by lancer:
// each pixel's 2^k samples are a (0,k,2)-net in every 2D dimension (one point in each of the
// 2^k elementary intervals of every shape), an aligned 2^j x 2^j block of pixels together is a
// (0,k+2j,2)-net (the hierarchical Morton order of Ahmed & Wonka 2020 behind the blue-noise
// error), 1D dimensions are stratified into 2^k intervals, values lie in [0,1), pixels get
// different points; and the film does not depend on passes, tiles, threads or a stop and resume
// (an invariance: the reference is the straight render).
#include "lancer/io/scene_loader.h"
#include "lancer/render/renderer.h"
#include "lancer/render/sampler.h"
#include "lancer/render/zsobol.h"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <vector>

namespace lancer {
namespace {

/// True when the points are a (0,m,2)-net in base 2: every 2^a x 2^(m-a) grid has one point per cell.
bool is_zero_m_two_net(const std::vector<Vec2>& pts, std::string& why) {
  const size_t n = pts.size();
  int m = 0;
  while ((size_t(1) << m) < n) ++m;
  if ((size_t(1) << m) != n) {
    why = "not a power of two";
    return false;
  }
  for (int a = 0; a <= m; ++a) {
    const uint32_t cols = 1U << a, rows = 1U << (m - a);
    std::vector<int> count(n, 0);
    for (const Vec2& p : pts) {
      if (!(p.x >= 0.0f && p.x < 1.0f && p.y >= 0.0f && p.y < 1.0f)) {
        why = "a point outside [0,1)^2";
        return false;
      }
      ++count[size_t(uint32_t(p.x * float(cols)) + cols * uint32_t(p.y * float(rows)))];
    }
    for (int c : count)
      if (c != 1) {
        why = "intervals " + std::to_string(cols) + " x " + std::to_string(rows) + " not one point each";
        return false;
      }
  }
  return true;
}

TEST(ZSobol, MortonIndexInterleavesTheCoordinates) {
  EXPECT_EQ(morton_2d(0, 0), 0u);
  EXPECT_EQ(morton_2d(1, 0), 1u);
  EXPECT_EQ(morton_2d(0, 1), 2u);
  EXPECT_EQ(morton_2d(3, 5), 0b100111u);  // x = 011, y = 101 -> y2 x2 y1 x1 y0 x0 = 1 0 0 1 1 1
}

TEST(ZSobol, EachPixelsSamplesAreAZeroKTwoNetInEveryDimension) {
  for (uint32_t k = 0; k <= 8; ++k) {
    const int spp = 1 << k;
    for (uint32_t seed : {0u, 7u}) {
      Sampler s(SamplerKind::ZSobol, spp, seed);
      for (const auto& [px, py] : {std::pair{0, 0}, {5, 3}, {130, 77}}) {
        for (uint32_t dim : {0u, 1u, 3u, 4u, 9u}) {
          std::vector<Vec2> pts;
          for (int i = 0; i < spp; ++i) {
            s.start(px, py, i);
            pts.push_back(s.get_2d_at(dim));
          }
          std::string why;
          EXPECT_TRUE(is_zero_m_two_net(pts, why)) << "spp " << spp << " pixel " << px << "," << py << " dim " << dim << ": " << why;
        }
      }
    }
  }
}

TEST(ZSobol, SubSamplesOfADimensionAreOneNetOverSppTimesCount) {
  // 8 spp x 4 light samples: 32 points, a (0,5,2)-net
  Sampler s(SamplerKind::ZSobol, 8, 2);
  std::vector<Vec2> pts;
  for (int i = 0; i < 8; ++i) {
    s.start(4, 9, i);
    for (uint32_t j = 0; j < 4; ++j) pts.push_back(s.get_2d_at(Sampler::first_free_dimension, j, 4));
  }
  std::string why;
  EXPECT_TRUE(is_zero_m_two_net(pts, why)) << why;
}

TEST(ZSobol, AlignedPixelBlocksTogetherAreANet) {
  // 2x2 pixels at 4 spp, 4x4 pixels at 1 and 2 spp: 16 or 32 points; the union must be a net
  for (const auto& [block, spp] : {std::pair{2, 4}, {4, 1}, {4, 2}, {2, 8}}) {
    Sampler s(SamplerKind::ZSobol, spp, 1);
    for (const auto& [bx, by] : {std::pair{0, 0}, {8, 4}, {36, 100}}) {
      for (uint32_t dim : {0u, 5u}) {
        std::vector<Vec2> pts;
        for (int y = by; y < by + block; ++y)
          for (int x = bx; x < bx + block; ++x)
            for (int i = 0; i < spp; ++i) {
              s.start(x, y, i);
              pts.push_back(s.get_2d_at(dim));
            }
        std::string why;
        EXPECT_TRUE(is_zero_m_two_net(pts, why)) << block << "x" << block << " pixels at " << bx << "," << by << ", " << spp << " spp: " << why;
      }
    }
  }
}

TEST(ZSobol, OneDimensionalSamplesAreStratified) {
  for (int spp : {1, 2, 4, 8, 16, 32, 64}) {
    Sampler s(SamplerKind::ZSobol, spp, 3);
    for (uint32_t dim : {0u, 4u}) {
      std::set<int> cells;
      for (int i = 0; i < spp; ++i) {
        s.start(11, 6, i);
        const float v = s.get_1d_at(dim);
        ASSERT_GE(v, 0.0f);
        ASSERT_LT(v, 1.0f);
        cells.insert(int(v * float(spp)));
      }
      EXPECT_EQ(cells.size(), size_t(spp)) << spp << " spp, dim " << dim;
    }
  }
}

TEST(ZSobol, PixelsAndDimensionsGetDifferentPoints) {
  Sampler s(SamplerKind::ZSobol, 1, 0);
  std::set<std::pair<float, float>> seen;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      s.start(x, y, 0);
      const Vec2 p = s.get_2d_at(3);
      seen.insert({p.x, p.y});
    }
  EXPECT_EQ(seen.size(), 64u * 64u);  // 4096 pixels at 1 spp: a (0,12,2)-net, all distinct
  s.start(7, 7, 0);
  EXPECT_NE(s.get_2d_at(3), s.get_2d_at(4));
  Sampler other_seed(SamplerKind::ZSobol, 1, 1);
  other_seed.start(7, 7, 0);
  EXPECT_NE(s.get_2d_at(3), other_seed.get_2d_at(3));
}

Scene whitted_zsobol() {
  Scene s = load_scene(std::string(LANCER_SOURCE_DIR) + "/scenes/whitted.json");
  s.render.width = 40, s.render.height = 30, s.render.spp = 8, s.render.seed = 3;
  s.render.sampler = "zsobol";
  s.commit();
  return s;
}

RenderOptions options_for(const Scene& s, int pass_spp, int tile, int threads) {
  RenderOptions o = render_options_for(s.render);
  o.pass_spp = pass_spp;
  o.tile_size = tile;
  o.threads = threads;
  o.track_variance = true;
  return o;
}

TEST(ZSobol, FilmDoesNotDependOnPassesTilesThreadsOrAStopAndResume) {
  const Scene s = whitted_zsobol();
  ASSERT_EQ(render_options_for(s.render).sampler, SamplerKind::ZSobol);
  const Image straight = render_image(s, options_for(s, 8, 16, 2)).film.to_state_image();
  for (const auto& [pass, tile, threads] : {std::tuple{0, 16, 2}, {1, 7, 1}, {3, 64, 2}}) {
    EXPECT_EQ(render_image(s, options_for(s, pass, tile, threads)).film.to_state_image().pixels, straight.pixels)
        << "passes of " << pass << ", tiles " << tile << ", threads " << threads;
  }
  // stop after 3 samples, resume from the stored film: the sample index goes on from 3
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
  RenderOptions rest = options_for(s, 0, 5, 1);
  rest.resume_film = &restored;
  rest.resume_spp = part.spp_done;
  EXPECT_EQ(render_image(s, rest).film.to_state_image().pixels, straight.pixels);
}

}  // namespace
}  // namespace lancer
