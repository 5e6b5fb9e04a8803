// Options shared by `lancer compare` and `lancer render --compare`: thresholds, channels, diff
// output, JSON, noise-aware mode; and running one comparison with its printed report.
#pragma once

#include "lancer/compare/thresholds.h"
#include "lancer/compare/welch_test.h"
#include "lancer/core/image.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lancer::app {

struct CompareArgs {
  CompareThresholds thresholds;
  std::vector<std::string> channels;
  std::string diff;
  bool json = false;
  bool noise_aware = false;
  NoiseAwareOptions noise;
};

/// Adds the threshold and output options to cmd.
/// for_render: on `lancer render`, where --alpha asks for an alpha channel, the noise-aware
/// significance is --noise-alpha only (`lancer compare` takes both names).
void add_compare_options(CLI::App* cmd, CompareArgs& args, bool for_render = false);

/// Compares, prints the report (text or JSON) to stdout, writes diff images; returns 0 when
/// within the thresholds (and, with --noise-aware, when no bias is detected), 1 otherwise.
int run_comparison(const Image& test, const std::string& test_name, const Image& reference,
                   const std::string& reference_name, const CompareArgs& args);

}  // namespace lancer::app
