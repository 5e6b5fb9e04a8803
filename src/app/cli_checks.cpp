// Command-line checks.
#include "app/cli_checks.h"

#include "lancer/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lancer::app {
namespace {

/// Whether text reads as a number that is not finite (what strtod gives NaN or infinity for).
bool non_finite_number(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  return end != begin && *end == '\0' && !std::isfinite(v);
}

}  // namespace

const CLI::Validator finite_number(
    [](std::string& value) -> std::string {
      // a list option hands over each element; a delimited one may be checked whole
      std::string::size_type start = 0;
      while (start <= value.size()) {
        const auto comma = value.find(',', start);
        const std::string part = value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (non_finite_number(part)) return fmt::format("{} is not a finite number", part);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      return "";
    },
    "", "FINITE");

const CLI::Validator non_negative(
    [](std::string& value) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || *end != '\0') return fmt::format("{} is not a number", value);
      if (!std::isfinite(v)) return fmt::format("{} is not a finite number", value);
      if (v < 0.0) return fmt::format("{} is negative (expected a number >= 0)", value);
      return "";
    },
    "NUMBER >= 0", "NON_NEGATIVE");

void require_finite_numbers(CLI::App* cmd) {
  for (CLI::Option* opt : cmd->get_options()) {
    // floating-point options only: a file or camera may well be called "inf"
    if (opt->get_expected_min() > 0 && opt->get_type_name().find("FLOAT") != std::string::npos) opt->check(finite_number);
  }
  for (CLI::App* sub : cmd->get_subcommands({})) require_finite_numbers(sub);
}

void check_triple(const std::vector<double>& v, const char* option) {
  if (v.size() != 3) throw UsageError(fmt::format("{} takes X,Y,Z (three numbers), got {}", option, v.size()));
}

std::string subcommand_of(int argc, char** argv, const std::vector<std::string>& names) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (std::find(names.begin(), names.end(), a) != names.end()) return a;
  }
  return "";
}

}  // namespace lancer::app
