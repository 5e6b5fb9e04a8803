// The pixel loop: image tiles over TBB, one sampler per pixel sample, results into the film.
#pragma once

#include "lancer/accel/ray_recorder.h"
#include "lancer/render/film.h"
#include "lancer/render/filter.h"
#include "lancer/render/ray_counts.h"
#include "lancer/render/sampler.h"
#include "lancer/render/whitted_integrator.h"
#include "lancer/scene/render_settings.h"

#include <atomic>
#include <functional>
#include <string>

namespace lancer {

class Scene;

struct RenderOptions {
  int threads = 0;     // 0 = all cores
  int tile_size = 16;  // pixels per tile side; the image does not depend on it
  SamplerKind sampler = SamplerKind::Sobol;
  PixelFilter filter;           // box of radius 0.5 = each sample counts for its own pixel only
  bool track_variance = false;  // the film also estimates each pixel's variance of the mean
  uint8_t aovs = 0;             // aov:: bits: the film also keeps these, filtered like the colour
  /// Pixel bounds [x0, x1) x [y0, y1) to render; empty (x1 <= x0) = the whole image. Pixels
  /// depend only on (pixel, sample, seed), so crops assemble into the full-frame image exactly.
  int crop_x0 = 0, crop_x1 = 0, crop_y0 = 0, crop_y1 = 0;
  IntegratorOptions integrator;
  /// Called with the fraction of the samples done (resumed ones included), at most every 100 ms,
  /// from one thread at a time, and once at the end with the fraction really done.
  std::function<void(double)> progress;

  // progressive rendering: the first pass takes 1 sample per pixel and each next pass twice as
  // many as the one before, capped so that a pass lasts about pass_seconds (pass_spp > 0: passes
  // of that fixed size). Every pixel adds its contributions in sample order whatever the passes,
  // so the film does not depend on where passes begin and end, bit for bit.
  double pass_seconds = 0.5;
  int pass_spp = 0;
  /// 0 = render on; 1 = stop after the current pass; 2 = abandon the current pass now.
  const std::atomic<int>* stop = nullptr;
  /// After each finished pass, with the film so far and the samples per pixel it holds.
  std::function<void(const Film&, int)> on_pass;
  /// Resume: a film holding the first resume_spp samples per pixel (same crop and settings).
  const Film* resume_film = nullptr;
  int resume_spp = 0;
  /// Camera rays traced 16 at a time (rtcIntersect16) instead of one by one; the image is the same.
  bool camera_packets = true;
  /// Keep every ray query (per thread, in order) for `lancer bench --trace-only`.
  bool record_rays = false;
  /// The wavefront integrator (render/wavefront_integrator.h) over batches of camera samples; the
  /// recursive one renders scenes with what it does not handle (RenderOutput::note says why).
  bool wavefront = false;
};

struct RenderOutput {
  Film film;         // the crop's pixels (the whole image without a crop)
  int spp_done = 0;  // samples per pixel the film holds (less than asked when stopped)
  int passes = 0;    // passes finished in this call
  int x0 = 0, y0 = 0;  // where the film sits in the full image
  RayCounts counts;
  double seconds = 0.0;
  std::vector<RayRecorder> rays;  // with record_rays: each thread's queries in the order traced
  std::string note;  // which integrator rendered, when it is not the one asked for (one line), else empty
};

/// The options a scene's render settings ask for (sampler, filter, depth, light sampling);
/// throws UsageError for an unknown sampler or filter name.
RenderOptions render_options_for(const RenderSettings& settings);

/// Renders scene (committed) with its render settings; bit-identical for any threads/tile_size.
RenderOutput render_image(const Scene& scene, const RenderOptions& options);

}  // namespace lancer
