// The options of `lancer render`, as parsed from the command line (shared by the render files).
#pragma once

#include "app/compare_options.h"
#include "lancer/io/gltf_loader.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lancer::app {

enum class Verbosity { Quiet, Normal, Verbose };

struct RenderArgs {
  std::string scene;
  std::vector<std::string> outputs;
  std::optional<int> spp, width, height, max_depth, split_depth;
  std::optional<double> scale;
  std::optional<uint32_t> seed;
  int threads = 0;
  float exposure = 0.0f;
  float ray_epsilon = 0.0f;
  std::optional<std::string> sampler, filter, light_sampling;
  std::optional<float> filter_radius;
  std::optional<int> light_samples, glossy_samples;
  bool no_glossy_mis = false;
  bool no_terminator_fix = false;
  bool robust = false;
  bool no_packets = false;
  std::string integrator = "whitted";  // whitted (recursive) or wavefront
  std::optional<float> aperture, focus_distance;
  std::vector<double> shutter;
  std::string env;             // environment: an image path or R,G,B
  std::optional<float> env_scale, env_rotate;
  // camera overrides (world space)
  std::vector<double> look_from, look_at, up;
  std::optional<double> fov;
  std::vector<std::string> sets;  // --set key.path=value on the native scene's JSON
  int tile_size = 16;
  GltfOptions gltf;
  bool no_default_lights = false;
  std::optional<std::string> camera;  // --camera NAME|INDEX
  std::optional<int> gltf_scene;      // --scene N
  bool variance = false;
  std::string aov;             // --aov albedo,normal,depth,...
  bool alpha = false;          // --alpha
  bool half = false;           // --half: half-float EXR
  int bits = 8;                // --bits: display outputs' integer depth
  std::string compare_reference;
  CompareArgs compare;
  // splitting and animation
  std::vector<int> crop;       // X0,X1,Y0,Y1
  std::string tile;            // I/N
  std::optional<int> frame;
  std::string frames;          // A-B
  double fps = 24.0;
  std::optional<double> time;  // seconds
  std::string progress = "bar";
  double checkpoint = 0.0;     // seconds between checkpoints, 0 = none
  bool resume = false;
  double grace = 2.0;          // seconds a stop waits for the current pass
  Verbosity verbosity = Verbosity::Normal;
};

}  // namespace lancer::app
