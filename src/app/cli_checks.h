// Command-line checks shared by the subcommands: finite numbers, X,Y,Z triples, the subcommand
// an error belongs to (so messages point at its help).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace lancer::app {

/// Rejects NaN and infinities ("nan", "inf", "1e999"): CLI11 would accept them as numbers.
extern const CLI::Validator finite_number;

/// A finite number >= 0 (CLI11's NonNegativeNumber lets NaN through and calls infinity out of range).
extern const CLI::Validator non_negative;

/// Adds finite_number to every floating-point option of cmd and of its subcommands, so that no
/// numeric option can receive a NaN or an infinity.
void require_finite_numbers(CLI::App* cmd);

/// "X,Y,Z" already split by CLI11 into three finite numbers, or a UsageError naming the option.
void check_triple(const std::vector<double>& v, const char* option);

/// The subcommand named on the command line ("render"), or "" when none.
std::string subcommand_of(int argc, char** argv, const std::vector<std::string>& names);

}  // namespace lancer::app
