// Comparison options and the printed report.
#include "app/compare_options.h"

#include "app/cli_checks.h"
#include "lancer/compare/diff_image.h"
#include "lancer/compare/image_metrics.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace lancer::app {
namespace {

nlohmann::json figures_json(const ErrorFigures& f) {
  return {{"channel", f.channel},
          {"mae", f.mae},
          {"rmse", f.rmse},
          {"relmse", f.relmse},
          {"psnr", std::isfinite(f.psnr) ? nlohmann::json(f.psnr) : nlohmann::json("inf")},
          {"max_error", f.max_error},
          {"max_pixel", {f.max_x, f.max_y}},
          {"max_channel", f.max_channel},
          {"over_threshold", f.over_threshold},
          {"over_percent", f.over_percent},
          {"nonfinite_test", f.nonfinite_test},
          {"nonfinite_reference", f.nonfinite_reference}};
}

std::string figures_row(const ErrorFigures& f) {
  return fmt::format("{:<8} {:>10.3e} {:>10.3e} {:>10.3e} {:>7.2f} {:>10.3e} {:<12} {:>8} {:<10} {:>6}/{}", f.channel,
                     f.mae, f.rmse, f.relmse, f.psnr, f.max_error, fmt::format("({}, {})", f.max_x, f.max_y),
                     f.over_threshold, fmt::format("({:.3f}%)", f.over_percent), f.nonfinite_test,
                     f.nonfinite_reference);
}

/// Whether an image holds display-encoded values (sRGB PNG/JPEG) rather than linear radiance:
/// OpenImageIO's oiio:ColorSpace when the file states it, else the file's extension.
bool display_encoded(const Image& img, const std::string& name) {
  const auto it = img.metadata.find("oiio:ColorSpace");
  std::string v = it != img.metadata.end() ? it->second : "";
  for (char& c : v) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (!v.empty()) return v.find("srgb") != std::string::npos || v.find("rec709") != std::string::npos || v.find("gamma") != std::string::npos;
  std::string ext = name.substr(std::min(name.size(), name.rfind('.') == std::string::npos ? name.size() : name.rfind('.')));
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

bool any_limit(const CompareArgs& a) {
  const CompareThresholds& t = a.thresholds;
  return t.max_mae || t.max_rmse || t.max_relmse || t.max_error || t.fail_percent || a.noise_aware;
}

}  // namespace

void add_compare_options(CLI::App* cmd, CompareArgs& a, bool for_render) {
  CompareThresholds& t = a.thresholds;
  cmd->add_option("--max-mae", t.max_mae, "Fail when the mean absolute error exceeds this");
  cmd->add_option("--max-rmse", t.max_rmse, "Fail when the RMSE exceeds this");
  cmd->add_option("--max-relmse", t.max_relmse, "Fail when the relative MSE, mean (a-b)^2/(b^2+0.01), exceeds this");
  cmd->add_option("--max-error", t.max_error, "Fail when any |a-b| exceeds this");
  cmd->add_option("--fail-threshold", t.fail_threshold, "Per-value |a-b| that counts a pixel as over (default 0.05)")
      ->check(non_negative);
  cmd->add_option("--fail-percent", t.fail_percent,
                  "Fail when more than this percentage of pixels is over the threshold (default 0 when no limit is given)");
  cmd->add_option("--max-nonfinite", t.max_nonfinite, "NaN/Inf values allowed in the test image (default 0)");
  cmd->add_option("--channels", a.channels, "Channels to compare (default: the primary layer, e.g. R,G,B)")->delimiter(',');
  cmd->add_option("--diff", a.diff, "Write a false-colour error image here (and the raw differences as EXR beside it)");
  cmd->add_flag("--json", a.json, "Print the figures as JSON");
  cmd->add_flag("--noise-aware", a.noise_aware,
                "Welch's t-test per pixel block on images rendered with --variance: fail on bias, not on noise");
  cmd->add_option("--block", a.noise.block_size, "Noise-aware block size in pixels (default 8)")->check(CLI::Range(1, 4096));
  cmd->add_option(for_render ? "--noise-alpha" : "--alpha,--noise-alpha", a.noise.alpha, "Noise-aware per-block significance (default 0.01)")->check(CLI::Range(1e-9, 0.5));
}

int run_comparison(const Image& test, const std::string& test_name, const Image& reference,
                   const std::string& reference_name, const CompareArgs& a) {
  const std::vector<std::string> channels = channels_to_compare(test, reference, a.channels);
  const CompareReport report = compare_images(test, reference, channels, a.thresholds.fail_threshold);
  // no limit given: idiff's rule, any pixel over the fail threshold fails
  CompareThresholds limits = a.thresholds;
  const bool strict_default = !any_limit(a);
  if (strict_default) limits.fail_percent = 0.0;
  std::vector<std::string> warnings;
  const bool test_display = display_encoded(test, test_name), reference_display = display_encoded(reference, reference_name);
  if (test_display != reference_display) {
    const std::string& display = test_display ? test_name : reference_name;
    const std::string& linear = test_display ? reference_name : test_name;
    warnings.push_back(fmt::format("{} is display-encoded (sRGB) and {} is linear: the figures compare different "
                                   "encodings (compare two EXR renders, or convert one: oiiotool {} --colorconvert sRGB linear -o OUT.exr)",
                                   display, linear, display));
  }
  for (const auto& w : warnings) fmt::print(stderr, "warning: {}\n", w);
  std::vector<std::string> violations = threshold_violations(report, limits);
  NoiseAwareResult noise;
  if (a.noise_aware) {
    noise = noise_aware_compare(test, reference, channels, a.noise);
    if (!noise.passed) {
      violations.push_back(fmt::format("bias detected: {} of {} block tests rejected at alpha {} (fails at {})",
                                       noise.rejected, noise.tests, a.noise.alpha, noise.critical));
    }
  }
  std::vector<std::string> written;
  if (!a.diff.empty()) {
    written = write_diff_images(a.diff, select_channels(test, channels), select_channels(reference, channels),
                                a.thresholds.fail_threshold);
  }
  const bool passed = violations.empty();

  if (a.json) {
    nlohmann::json j = {{"test", test_name},
                        {"reference", reference_name},
                        {"width", report.width},
                        {"height", report.height},
                        {"fail_threshold", report.fail_threshold},
                        {"overall", figures_json(report.overall)},
                        {"violations", violations},
                        {"warnings", warnings},
                        {"default_limits", strict_default},
                        {"passed", passed},
                        {"diff_images", written}};
    for (const ErrorFigures& f : report.channels) j["channels"].push_back(figures_json(f));
    if (a.noise_aware) {
      j["noise_aware"] = {{"tests", noise.tests}, {"rejected", noise.rejected}, {"critical", noise.critical},
                          {"rejected_fraction", noise.rejected_fraction}, {"alpha", a.noise.alpha},
                          {"block", a.noise.block_size}, {"passed", noise.passed}};
    }
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("{} vs {} ({}x{}, fail threshold {})\n", test_name, reference_name, report.width, report.height,
               report.fail_threshold);
    fmt::print("{:<8} {:>10} {:>10} {:>10} {:>7} {:>10} {:<12} {:>8} {:<10} {}\n", "channel", "MAE", "RMSE", "relMSE",
               "PSNR", "max error", "at pixel", "over", "", "NaN/Inf test/ref");
    for (const ErrorFigures& f : report.channels) fmt::print("{}\n", figures_row(f));
    fmt::print("{}\n", figures_row(report.overall));
    if (a.noise_aware) {
      fmt::print("noise-aware: {} of {} block tests rejected at alpha {} ({:.2f}%), fails at {}\n", noise.rejected,
                 noise.tests, a.noise.alpha, 100.0 * noise.rejected_fraction, noise.critical);
    }
    if (strict_default) {
      fmt::print("no limits given: any pixel over the fail threshold {} fails (--fail-percent P allows P %)\n",
                 report.fail_threshold);
    }
    for (const auto& w : written) fmt::print("wrote {}\n", w);
    if (passed) fmt::print("PASS\n");
    for (const auto& v : violations) fmt::print("FAIL: {}\n", v);
  }
  return passed ? 0 : 1;
}

}  // namespace lancer::app
