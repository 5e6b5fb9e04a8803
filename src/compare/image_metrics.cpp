// Image comparison figures: MAE, RMSE, max error and the failure count as OpenImageIO's
// ImageBufAlgo::compare computes them, with relMSE in the same pass (oiio_compare.h); PSNR and
// NaN/Inf counts.
#include "lancer/compare/image_metrics.h"

#include "compare/oiio_compare.h"
#include "lancer/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace lancer {
namespace {

int channel_index(const Image& img, const std::string& name) {
  const auto it = std::find(img.channels.begin(), img.channels.end(), name);
  return it == img.channels.end() ? -1 : int(it - img.channels.begin());
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

Image select_channels(const Image& image, const std::vector<std::string>& channels) {
  Image out;
  out.width = image.width;
  out.height = image.height;
  out.channels = channels;
  out.metadata = image.metadata;
  std::vector<int> idx;
  idx.reserve(channels.size());
  for (const auto& name : channels) idx.push_back(channel_index(image, name));
  out.pixels.resize(size_t(image.width) * image.height * channels.size());
  const size_t n = size_t(image.width) * image.height;
  for (size_t p = 0; p < n; ++p)
    for (size_t c = 0; c < channels.size(); ++c)
      out.pixels[p * channels.size() + c] = image.pixels[p * image.channels.size() + size_t(idx[c])];
  return out;
}

std::vector<std::string> channels_to_compare(const Image& test, const Image& reference,
                                             const std::vector<std::string>& requested) {
  if (!requested.empty()) {
    for (const auto& name : requested) {
      if (channel_index(test, name) < 0) throw UsageError(fmt::format("test image has no channel \"{}\" (it has {})", name, join(test.channels)));
      if (channel_index(reference, name) < 0) throw UsageError(fmt::format("reference image has no channel \"{}\" (it has {})", name, join(reference.channels)));
    }
    return requested;
  }
  auto primary = [](const Image& img) {
    std::vector<std::string> out;
    for (const auto& c : img.channels)
      if (c.find('.') == std::string::npos) out.push_back(c);
    return out;
  };
  const std::vector<std::string> a = primary(test);
  std::vector<std::string> b = primary(reference);
  if (std::set<std::string>(a.begin(), a.end()) != std::set<std::string>(b.begin(), b.end())) {
    throw UsageError(fmt::format("the images have different channels (test {}, reference {}); choose with --channels",
                                 join(a), join(b)));
  }
  return b;
}

CompareReport compare_images(const Image& test_in, const Image& reference_in, const std::vector<std::string>& channels,
                             double fail_threshold) {
  if (test_in.width != reference_in.width || test_in.height != reference_in.height) {
    throw UsageError(fmt::format("the images have different sizes: test {}x{}, reference {}x{}", test_in.width,
                                 test_in.height, reference_in.width, reference_in.height));
  }
  // figures on finite values: NaN/Inf are counted, then read as 0
  Image ta = select_channels(test_in, channels), tb = select_channels(reference_in, channels);
  CompareReport report;
  report.width = ta.width;
  report.height = ta.height;
  report.fail_threshold = fail_threshold;
  const int nc = int(channels.size());
  std::vector<size_t> nonfinite_test(size_t(nc), 0), nonfinite_ref(size_t(nc), 0);
  for (size_t i = 0, c = 0; i < ta.pixels.size(); ++i, c = c + 1 == size_t(nc) ? 0 : c + 1) {
    if (!std::isfinite(ta.pixels[i])) {
      ++nonfinite_test[c];
      ta.pixels[i] = 0.0f;
    }
    if (!std::isfinite(tb.pixels[i])) {
      ++nonfinite_ref[c];
      tb.pixels[i] = 0.0f;
    }
  }
  const double pixels = double(ta.width) * ta.height;
  const std::vector<CompareResults> results = compare_like_oiio(ta, tb, float(fail_threshold));

  auto figures = [&](const CompareResults& r, int c0, int c1, const std::string& name) {
    ErrorFigures f;
    f.channel = name;
    f.mae = r.meanerror;
    f.rmse = r.rms_error;
    f.psnr = r.rms_error > 0.0 ? 20.0 * std::log10(1.0 / r.rms_error) : std::numeric_limits<double>::infinity();
    f.max_error = r.maxerror;
    f.max_x = r.maxx;
    f.max_y = r.maxy;
    f.max_channel = channels[size_t(std::clamp(r.maxc, 0, nc - 1))];
    f.over_threshold = size_t(r.nfail);
    f.over_percent = 100.0 * double(r.nfail) / pixels;
    f.relmse = r.relsum / (pixels * (c1 - c0));
    for (int c = c0; c < c1; ++c) {
      f.nonfinite_test += nonfinite_test[size_t(c)];
      f.nonfinite_reference += nonfinite_ref[size_t(c)];
    }
    return f;
  };
  for (int c = 0; c < nc; ++c) report.channels.push_back(figures(results[size_t(c)], c, c + 1, channels[size_t(c)]));
  report.overall = figures(results[size_t(nc)], 0, nc, "all");
  return report;
}

}  // namespace lancer
