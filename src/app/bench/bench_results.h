// What `lancer bench` measures: one row per (scene, strategy, spp), and the trace-only rows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lancer::app {

/// A sampling strategy: sampler x light sampling x threads.
struct Strategy {
  std::string sampler;
  std::string light_sampling;
  int threads = 0;
  bool wavefront = false;  // --integrator wavefront
  std::string label() const;
};

/// Wall-clock figures over the repeats of one configuration.
struct Timing {
  double median = 0.0, min = 0.0, max = 0.0;
};

/// Median, min and max of samples (which must not be empty).
Timing summarize(std::vector<double> samples);

struct BenchRow {
  std::string scene;
  Strategy strategy;
  int spp = 0;
  int repeats = 0;
  Timing seconds;
  uint64_t camera = 0, shadow = 0, reflection = 0, refraction = 0;
  double rmse = 0.0, relmse = 0.0;
  uint64_t total_rays() const { return camera + shadow + reflection + refraction; }
  double mrays_per_second() const { return seconds.median > 0.0 ? double(total_rays()) * 1e-6 / seconds.median : 0.0; }
};

/// Error against time for one strategy: relMSE = a * seconds^slope fitted by least squares in
/// log-log, and the time to reach a target relMSE (interpolated between measured points, or
/// extrapolated along the fit when no pair brackets it).
struct ConvergenceFit {
  double slope = 0.0, log_a = 0.0;
  double time_to_target = 0.0;
  bool extrapolated = false;  // no measured pair brackets the target: read off the fit
  bool upper_bound = false;   // the fastest run is already below the target
  bool valid = false;
};
ConvergenceFit fit_convergence(const std::vector<const BenchRow*>& rows, double target_relmse);

struct SceneBench {
  std::string scene;       // path as given
  std::string name;        // file stem
  int width = 0, height = 0;
  std::string reference;   // how the reference was made ("analytic ...", "1024 spp ...")
  std::string reference_path;  // the reference file ("analytic" when computed)
  double reference_noise_relmse = 0.0;  // expected relMSE of the reference itself (0 = exact)
  uint64_t triangles = 0;
  double load_build_seconds = 0.0;
  std::vector<BenchRow> rows;
};

/// `--trace-only`: the render's own rays replayed through Embree with no shading.
struct TraceRow {
  std::string scene;
  std::string accel;   // BVH settings (quality[+compact][+robust])
  int threads = 0;
  int spp = 0;
  uint64_t triangles = 0;
  double build_seconds = 0.0;
  double bvh_bytes = 0.0;
  Timing render;        // end-to-end render (no recording), camera rays in 16-ray packets (the default)
  Timing render_single; // the same with camera rays one by one
  uint64_t rays = 0, camera_rays = 0, shadow_rays = 0;
  Timing replay;       // all queries, recorded order, rtcIntersect1 / rtcOccluded1
  Timing camera_single, camera_packet, shadow_single, shadow_packet;
  double render_mrays() const { return render.median > 0.0 ? double(rays) * 1e-6 / render.median : 0.0; }
  double replay_mrays() const { return replay.median > 0.0 ? double(rays) * 1e-6 / replay.median : 0.0; }
};

}  // namespace lancer::app
