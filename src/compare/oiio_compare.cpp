// ImageBufAlgo::compare's arithmetic (OpenImageIO 2.4, src/libOpenImageIO/imagebufalgo_compare.cpp):
// per value |a - b| in float, widened to double; sums in double over batches of 4096 pixels
// in scanline order, each batch sum then added to the total; the largest error is the first
// one seen that is not <= the current maximum. Each channel and the whole image have their own
// sums, fed in the order a compare over that ROI would feed them, so one pass gives them all.
#include "compare/oiio_compare.h"

#include <cmath>

namespace lancer {
namespace {

struct Sums {
  CompareResults r;
  double total = 0.0, total_sq = 0.0, batch = 0.0, batch_sq = 0.0;
  bool failed = false;  // this pixel already counted

  void add(double f, float meanabs, double relmse_term, float failthresh, int x, int y, int c) {
    batch += f;
    batch_sq += f * f;
    r.relsum += relmse_term;
    if (!(f <= r.maxerror)) {
      r.maxerror = f;
      r.maxx = x, r.maxy = y, r.maxc = c;
    }
    // OpenImageIO's relative error f / meanabs against a relative threshold of 0
    if (!failed && !(f <= failthresh) && !((meanabs > 0.0f ? f / meanabs : 0.0) <= 0.0)) {
      ++r.nfail;
      failed = true;
    }
  }
  void end_batch() {
    total += batch;
    total_sq += batch_sq;
    batch = batch_sq = 0.0;
  }
};

}  // namespace

std::vector<CompareResults> compare_like_oiio(const Image& a, const Image& b, float failthresh) {
  const size_t nc = a.channels.size();
  const size_t npixels = size_t(a.width) * size_t(a.height);
  std::vector<Sums> sums(nc + 1);  // each channel, then all
  Sums& all = sums[nc];
  constexpr size_t batch = 4096;
  for (size_t p0 = 0; p0 < npixels; p0 += batch) {
    int x = int(p0 % size_t(a.width)), y = int(p0 / size_t(a.width));
    for (size_t p = p0; p < npixels && p < p0 + batch; ++p, ++x) {
      if (x == a.width) x = 0, ++y;
      all.failed = false;
      for (size_t c = 0; c < nc; ++c) {
        const float av = a.pixels[p * nc + c], bv = b.pixels[p * nc + c];
        // OpenImageIO's lerp(|a|, |b|, 0.5) in double, stored as float
        const float meanabs = float(std::abs(av) * (1.0 - 0.5) + 0.5 * std::abs(bv));
        const double f = std::abs(av - bv);
        const double d = double(av) - double(bv), relmse_term = d * d / (double(bv) * double(bv) + 0.01);
        sums[c].failed = false;
        sums[c].add(f, meanabs, relmse_term, failthresh, x, y, int(c));
        all.add(f, meanabs, relmse_term, failthresh, x, y, int(c));
      }
    }
    for (Sums& s : sums) s.end_batch();
  }
  std::vector<CompareResults> out;
  for (size_t i = 0; i <= nc; ++i) {
    const double nvals = double(npixels * (i < nc ? 1 : nc));
    CompareResults r = sums[i].r;
    r.meanerror = sums[i].total / nvals;
    r.rms_error = std::sqrt(sums[i].total_sq / nvals);
    out.push_back(r);
  }
  return out;
}

}  // namespace lancer
