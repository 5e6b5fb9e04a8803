// Samplers: determinism, range and stratification, and anti-aliasing convergence: stratified and
// Sobol sampling converge faster than independent sampling on pixels crossed by an edge.
#include "lancer/core/hash.h"
#include "lancer/render/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

namespace lancer {
namespace {

TEST(Sampler, DeterministicInPixelSampleAndSeed) {
  for (SamplerKind k : {SamplerKind::Regular, SamplerKind::Stratified, SamplerKind::Independent, SamplerKind::Sobol, SamplerKind::ZSobol}) {
    Sampler a(k, 16, 5), b(k, 16, 5), c(k, 16, 6);
    a.start(3, 4, 7);
    b.start(3, 4, 7);
    c.start(3, 4, 7);
    const Vec2 pa = a.get_2d(), pb = b.get_2d(), pc = c.get_2d();
    EXPECT_EQ(pa, pb) << sampler_name(k);
    if (k != SamplerKind::Regular) {
      EXPECT_NE(pa, pc) << sampler_name(k);
    }
    for (int s = 0; s < 16; ++s) {
      a.start(1, 2, s);
      for (int d = 0; d < 6; ++d) {
        const Vec2 p = a.get_2d();
        EXPECT_GE(p.x, 0.0f);
        EXPECT_LT(p.x, 1.0f);
        EXPECT_GE(p.y, 0.0f);
        EXPECT_LT(p.y, 1.0f);
      }
    }
  }
}

TEST(Sampler, RegularPatternIsCentredAndStratifiedForAnySampleCount) {
  // bug J: for spp that is not a square the regular grid left cells empty (spp 3: centroid
  // (5/12, 5/12)); every count must give cell centres whose mean is the pixel centre
  for (int spp : {1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 16, 17}) {
    for (uint32_t count : {1u, 3u}) {
      Sampler s(SamplerKind::Regular, spp, 1);
      const uint32_t n = uint32_t(spp) * count;
      double mx = 0.0, my = 0.0;
      for (int i = 0; i < spp; ++i) {
        s.start(2, 3, i);
        for (uint32_t j = 0; j < count; ++j) {
          const Vec2 p = s.get_2d_at(Sampler::first_free_dimension, j, count);
          mx += p.x, my += p.y;
        }
      }
      EXPECT_NEAR(mx / n, 0.5, 1e-6) << spp << " x " << count;
      EXPECT_NEAR(my / n, 0.5, 1e-6) << spp << " x " << count;
    }
  }
}

TEST(Sampler, StratifiedAndSobolFillEveryStratum) {
  for (SamplerKind k : {SamplerKind::Regular, SamplerKind::Stratified, SamplerKind::Sobol, SamplerKind::ZSobol}) {
    // 16 samples: one per cell of a 4 x 4 grid, in every dimension pair
    for (int dim = 0; dim < 4; ++dim) {
      std::map<int, int> cells;
      Sampler s(k, 16, 1);
      for (int i = 0; i < 16; ++i) {
        s.start(9, 9, i);
        Vec2 p;
        for (int d = 0; d <= dim; ++d) p = s.get_2d();
        ++cells[int(p.x * 4) + 4 * int(p.y * 4)];
      }
      EXPECT_EQ(cells.size(), 16u) << sampler_name(k) << " dim " << dim;
    }
  }
}

// fraction of the unit square where a*x + b*y < c (Sutherland-Hodgman clip, then shoelace)
double coverage(double a, double b, double c) {
  std::vector<std::pair<double, double>> poly = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto p = poly[i], q = poly[(i + 1) % poly.size()];
    const double fp = a * p.first + b * p.second - c, fq = a * q.first + b * q.second - c;
    if (fp < 0) out.push_back(p);
    if ((fp < 0) != (fq < 0)) {
      const double t = fp / (fp - fq);
      out.push_back({p.first + t * (q.first - p.first), p.second + t * (q.second - p.second)});
    }
  }
  double area = 0.0;
  for (size_t i = 0; i < out.size(); ++i) {
    const auto p = out[i], q = out[(i + 1) % out.size()];
    area += p.first * q.second - q.first * p.second;
  }
  return std::abs(area) * 0.5;
}

double aa_rmse(SamplerKind kind, int spp) {
  const int pixels = 3000;
  double sq = 0.0;
  for (int i = 0; i < pixels; ++i) {
    // an edge through the pixel at a random angle and offset
    const double angle = 2.0 * M_PI * unit_float(hash_combine(1, uint32_t(i)));
    const double a = std::cos(angle), b = std::sin(angle);
    const double c = a * 0.5 + b * 0.5 + 0.5 * (unit_float(hash_combine(2, uint32_t(i))) - 0.5);
    Sampler s(kind, spp, 17);
    int inside = 0;
    for (int k = 0; k < spp; ++k) {
      s.start(i % 64, i / 64, k);
      const Vec2 p = s.get_2d();
      inside += a * p.x + b * p.y < c;
    }
    const double e = double(inside) / spp - coverage(a, b, c);
    sq += e * e;
  }
  return std::sqrt(sq / pixels);
}

TEST(Sampler, AntiAliasingConvergesFasterWithStratificationAndSobol) {
  const int counts[] = {4, 16, 64, 256};
  std::map<SamplerKind, double> slope;
  std::printf("edge anti-aliasing RMSE (3000 pixels)\n  spp   regular  stratified  independent     sobol\n");
  std::map<SamplerKind, std::vector<double>> rmse;
  for (int spp : counts)
    for (SamplerKind k : {SamplerKind::Regular, SamplerKind::Stratified, SamplerKind::Independent, SamplerKind::Sobol})
      rmse[k].push_back(aa_rmse(k, spp));
  for (size_t i = 0; i < std::size(counts); ++i) {
    std::printf("  %3d  %8.5f  %10.5f  %11.5f  %8.5f\n", counts[i], rmse[SamplerKind::Regular][i], rmse[SamplerKind::Stratified][i],
                rmse[SamplerKind::Independent][i], rmse[SamplerKind::Sobol][i]);
  }
  for (auto& [k, v] : rmse) {
    // least-squares slope of log(rmse) against log(spp)
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      const double x = std::log(double(counts[i])), y = std::log(v[i]);
      sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double n = double(v.size());
    slope[k] = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  }
  std::printf("  slope %8.3f  %10.3f  %11.3f  %8.3f\n", slope[SamplerKind::Regular], slope[SamplerKind::Stratified],
              slope[SamplerKind::Independent], slope[SamplerKind::Sobol]);
  EXPECT_NEAR(slope[SamplerKind::Independent], -0.5, 0.1);
  EXPECT_LT(slope[SamplerKind::Stratified], slope[SamplerKind::Independent] - 0.15);
  EXPECT_LT(slope[SamplerKind::Sobol], slope[SamplerKind::Independent] - 0.15);
  for (size_t i = 1; i < std::size(counts); ++i) {
    EXPECT_LT(rmse[SamplerKind::Stratified][i], rmse[SamplerKind::Independent][i]);
    EXPECT_LT(rmse[SamplerKind::Sobol][i], rmse[SamplerKind::Independent][i]);
  }
}

}  // namespace
}  // namespace lancer
