// Small scenes built in code for render tests, and helpers to run the lancer binary.
#pragma once

#include "lancer/scene/scene.h"

#include <string>

namespace lancer::test {

/// A diffuse square of half-size `half` at y = 0 facing +y, albedo a, and a point light of
/// intensity I at `light`; the camera looks straight down from `eye`.
Scene plane_with_point_light(float albedo, float intensity, const DVec3& light, const DVec3& eye, double half = 10.0);

/// Result of running the lancer executable.
struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// Runs `lancer <args>` (args already shell-quoted where needed), with environment assignments
/// `env` ("NAME=value ...") when given.
RunResult run_lancer(const std::string& args, const std::string& env = "");

/// Runs a shell command line (stdout and stderr together); the word LANCER in it is replaced by the binary.
RunResult run_shell(const std::string& command);

/// A fresh empty folder under the system temp dir.
std::string temp_dir(const std::string& name);

/// Writes text to path.
void write_file(const std::string& path, const std::string& text);

bool file_exists(const std::string& path);

}  // namespace lancer::test
