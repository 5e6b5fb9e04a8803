// The reference a bench scene's errors are measured against: a given file, the analytic image,
// or a high-sample render made once and cached.
#pragma once

#include "lancer/core/image.h"
#include "lancer/scene/scene.h"

#include <string>

namespace lancer::app {

struct BenchReference {
  Image image;
  std::string description;
  std::string path;           // the file it came from or was cached in ("analytic" when computed)
  double noise_relmse = 0.0;  // the reference's own expected relMSE (0 for exact images)
};

struct ReferenceRequest {
  std::string given;        // a file, "analytic", or empty (analytic when possible, else cached)
  std::string scene_path;   // hashed with the settings for the cache key
  int spp = 1024;           // high-sample render
  std::string cache_dir;
  bool refresh = false;     // re-render even when cached
  int threads = 0;
};

/// scene must be committed with the bench's width, height and depth.
BenchReference bench_reference(Scene& scene, const ReferenceRequest& request);

/// Writes text to path through a temporary file renamed into place.
void write_text_atomic(const std::string& path, const std::string& text);

}  // namespace lancer::app
