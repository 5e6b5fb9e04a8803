// Tiled rendering with TBB: every pixel's samples depend only on (pixel, sample, seed).
#include "lancer/render/renderer.h"

#include "lancer/core/error.h"
#include "lancer/render/wavefront_integrator.h"
#include "lancer/scene/scene.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

namespace lancer {
namespace {

struct ThreadState {
  ThreadState(const Scene& scene, const IntegratorOptions& options, bool record, bool wave)
      : integrator(scene, options), recorder(record ? std::make_unique<RayRecorder>() : nullptr) {
    if (record) recording.emplace(scene, options, RecordingRayTap{recorder.get()});
    if (wave) wavefront = std::make_unique<WavefrontIntegrator>(scene, options);
  }
  /// Radiance along a camera ray (first_hit: its packet query's result, or null for a miss), and
  /// its first visible hit for the AOVs when primary is given.
  Rgb li(const Ray& ray, const RawHit* first_hit, bool first_known, Sampler& sampler, PrimaryHit* primary) {
    if (recording) {
      return first_known ? recording->li_from_hit(ray, first_hit, sampler, counts, stack, primary)
                         : recording->li(ray, sampler, counts, stack, primary);
    }
    return first_known ? integrator.li_from_hit(ray, first_hit, sampler, counts, stack, primary)
                       : integrator.li(ray, sampler, counts, stack, primary);
  }
  WhittedIntegrator integrator;  // one per thread: it keeps per-call scratch state
  std::unique_ptr<RayRecorder> recorder;                  // with options.record_rays
  std::optional<RecordingWhittedIntegrator> recording;    // the same, appending each ray to recorder
  std::unique_ptr<WavefrontIntegrator> wavefront;  // with options.wavefront, when the scene allows it
  RayCounts counts;
  std::vector<PendingRay> stack;
};

/// Camera samples per wavefront batch (a multiple of the 16-ray packet).
constexpr int wavefront_batch = 1024;

using Clock = std::chrono::steady_clock;

}  // namespace

RenderOptions render_options_for(const RenderSettings& rs) {
  RenderOptions o;
  if (!parse_sampler_kind(rs.sampler, o.sampler)) throw UsageError("unknown sampler \"" + rs.sampler + "\"");
  if (!parse_filter_kind(rs.filter, o.filter.kind)) throw UsageError("unknown filter \"" + rs.filter + "\"");
  o.filter.radius = rs.filter_radius > 0.0f ? rs.filter_radius : default_filter_radius(o.filter.kind);
  o.integrator.max_depth = rs.max_depth;
  o.integrator.split_depth = rs.split_depth;
  o.integrator.light_samples = rs.light_samples;
  o.integrator.light_sampling = rs.light_sampling;
  o.integrator.glossy_samples = rs.glossy_samples;
  return o;
}

RenderOutput render_image(const Scene& scene, const RenderOptions& options) {
  const RenderSettings& rs = scene.render;
  RenderOutput out;
  const bool cropped = options.crop_x1 > options.crop_x0 && options.crop_y1 > options.crop_y0;
  const int cx0 = cropped ? std::clamp(options.crop_x0, 0, rs.width) : 0, cx1 = cropped ? std::clamp(options.crop_x1, 0, rs.width) : rs.width;
  const int cy0 = cropped ? std::clamp(options.crop_y0, 0, rs.height) : 0, cy1 = cropped ? std::clamp(options.crop_y1, 0, rs.height) : rs.height;
  out.x0 = cx0;
  out.y0 = cy0;
  out.film = Film(cx1 - cx0, cy1 - cy0, options.track_variance, options.aovs);
  const int tile = std::max(1, options.tile_size);
  // tiles are laid on the full image's grid, so a crop renders each pixel as the full frame does
  const int tx_first = cx0 / tile, ty_first = cy0 / tile;
  const int tiles_x = (cx1 + tile - 1) / tile - tx_first;
  const int tiles_y = (cy1 + tile - 1) / tile - ty_first;
  const int tile_count = tiles_x * tiles_y;

  const CameraRays& camera = scene.camera_rays();
  bool wave = options.wavefront;
  if (wave) {
    const std::string why = wavefront_unsupported(scene, options.record_rays);
    if (!why.empty()) {
      out.note = "wavefront integrator: " + why + " not supported yet, rendered by the recursive integrator";
      wave = false;
    }
  }
  tbb::enumerable_thread_specific<ThreadState> states(
      [&] { return ThreadState(scene, options.integrator, options.record_rays, wave); });
  std::atomic<int> tiles_done{0};
  std::mutex progress_mutex;
  const auto start = Clock::now();
  auto last_report = start;

  const PixelFilter& filter = options.filter;
  const bool moving = scene.has_motion();
  const bool packets = options.camera_packets;
  const bool aovs = options.aovs != 0;
  const DVec3 world_origin = scene.render_origin();
  const bool own_pixel_only = filter.kind == FilterKind::Box && filter.radius <= 0.5f;
  // samples of pixels this far outside a tile still reach its pixels through the filter
  const int margin = own_pixel_only ? 0 : int(std::ceil(filter.radius - 0.5f));

  int s_begin = 0, s_end = 0;  // the current pass's sample range
  Film& film = out.film;        // tiles add straight into it: each pixel belongs to one tile
  auto stopped_now = [&] { return options.stop && options.stop->load(std::memory_order_relaxed) >= 2; };
  auto render_tile = [&](int t) {
    if (stopped_now()) return;  // abandon the pass
    ThreadState& state = states.local();
    Sampler sampler(options.sampler, rs.spp, rs.seed);
    const int x0 = std::max(cx0, (tx_first + t % tiles_x) * tile), y0 = std::max(cy0, (ty_first + t / tiles_x) * tile);
    const int x1 = std::min((tx_first + t % tiles_x + 1) * tile, cx1), y1 = std::min((ty_first + t / tiles_x + 1) * tile, cy1);
    // the per-sample lambdas are forced inline: out of line they cost 15 to 30 instructions per
    // sample (callgrind), about 10 % of this loop's own work
    // the film's share of one sample: its own pixel, or every pixel of the tile its filter reaches
    // the AOVs of a sample, from its camera ray's first visible hit
    auto aov_sample = [&](const PrimaryHit& h, float time) {
      AovSample a;
      if (!h.hit) return a;
      a.hit = true;
      a.albedo = h.albedo;
      a.normal = h.normal;
      a.depth = float(camera.view_depth(h.p, time));
      a.position = Vec3(DVec3(h.p) + world_origin);
      return a;
    };
    auto accumulate = [&](int sx, int sy, float px, float py, bool inside, Rgb l, const PrimaryHit& h, float time)
                          __attribute__((always_inline)) {
      if (!is_finite(l)) {
        if (inside) ++state.counts.nonfinite_samples;
        l = Rgb(0.0f);
      }
      AovSample a;
      if (aovs) a = aov_sample(h, time);
      if (own_pixel_only) {
        film.add(sx - cx0, sy - cy0, l);
        if (aovs) film.add_aov(sx - cx0, sy - cy0, a, 1.0f);
        return;
      }
      if (inside) film.add_to_variance(sx - cx0, sy - cy0, l);
      const int tx0 = std::max(x0, int(std::floor(px - filter.radius - 0.5f)));
      const int tx1 = std::min(x1 - 1, int(std::ceil(px + filter.radius - 0.5f)));
      const int ty0 = std::max(y0, int(std::floor(py - filter.radius - 0.5f)));
      const int ty1 = std::min(y1 - 1, int(std::ceil(py + filter.radius - 0.5f)));
      for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
          const float w = filter.eval(float(tx) + 0.5f - px, float(ty) + 0.5f - py);
          if (w != 0.0f) {
            film.add_weighted(tx - cx0, ty - cy0, l, w);
            if (aovs) film.add_aov(tx - cx0, ty - cy0, a, w);
          }
        }
      }
    };
    // camera rays in packets of 16 consecutive samples (same order of film additions as one by one)
    struct PacketSample {
      int sx, sy, s;
      float px, py;
      bool inside;
    };
    PacketSample batch[16];
    Ray rays[16];
    RawHit hits[16];
    bool hit[16];
    int queued = 0;
    auto flush = [&]() __attribute__((always_inline)) {
      if (queued == 0) return;
      if (state.recorder) {
        for (int i = 0; i < queued; ++i) state.recorder->rays.push_back({rays[i], false, true});
      }
      scene.accel().intersect16(rays, queued, hits, hit);
      for (int i = 0; i < queued; ++i) {
        const PacketSample& c = batch[i];
        sampler.start(c.sx, c.sy, c.s);
        PrimaryHit h;
        const Rgb l = state.li(rays[i], hit[i] ? &hits[i] : nullptr, true, sampler, aovs ? &h : nullptr);
        accumulate(c.sx, c.sy, c.px, c.py, c.inside, l, h, rays[i].time);
      }
      queued = 0;
    };
    // the wavefront integrator's batch: consecutive (pixel, sample) camera samples, handed to the
    // film in the same order
    struct WaveSample {
      float px, py;
      bool inside;
    };
    std::vector<CameraSample> wave_samples;
    std::vector<WaveSample> wave_film;
    std::vector<Rgb> wave_radiance;
    std::vector<PrimaryHit> wave_primary;
    auto wave_flush = [&] {
      const int n = int(wave_samples.size());
      if (n == 0) return;
      wave_radiance.resize(size_t(n));
      if (aovs) wave_primary.resize(size_t(n));
      state.wavefront->render(wave_samples.data(), n, sampler, state.counts, wave_radiance.data(),
                              aovs ? wave_primary.data() : nullptr);
      const PrimaryHit none;
      for (int i = 0; i < n; ++i) {
        const CameraSample& c = wave_samples[size_t(i)];
        const WaveSample& w = wave_film[size_t(i)];
        accumulate(c.px, c.py, w.px, w.py, w.inside, wave_radiance[size_t(i)], aovs ? wave_primary[size_t(i)] : none, c.ray.time);
      }
      wave_samples.clear();
      wave_film.clear();
    };
    auto trace = [&](int sx, int sy, int s, bool inside) __attribute__((always_inline)) {
      sampler.start(sx, sy, s);
      const Vec2 jitter = sampler.get_2d_at(Sampler::pixel_dimension);
      const float px = float(sx) + jitter.x, py = float(sy) + jitter.y;
      // lens and time samples only for scenes that use them
      const Vec2 lens = camera.has_aperture() ? sampler.get_2d_at(Sampler::lens_dimension) : Vec2(0.5f);
      const float time = moving ? sampler.get_1d_at(Sampler::time_dimension) : 0.0f;
      const Ray ray = camera.generate(px, py, lens, time);
      if (state.wavefront) {
        wave_samples.push_back({ray, sx, sy, s});
        wave_film.push_back({px, py, inside});
        if (int(wave_samples.size()) == wavefront_batch) wave_flush();
        return;
      }
      if (packets) {
        batch[queued] = {sx, sy, s, px, py, inside};
        rays[queued] = ray;
        if (++queued == 16) flush();
        return;
      }
      PrimaryHit h;
      const Rgb l = state.li(ray, nullptr, false, sampler, aovs ? &h : nullptr);
      accumulate(sx, sy, px, py, inside, l, h, ray.time);
    };
    // each target pixel receives its contributions in one order whatever the tile size and the
    // passes: by sample index, and for one sample index by source pixel in raster order
    const int ry0 = std::max(0, y0 - margin), ry1 = std::min(rs.height, y1 + margin);
    const int rx0 = std::max(0, x0 - margin), rx1 = std::min(rs.width, x1 + margin);
    if (own_pixel_only) {
      // a pixel only receives its own samples: pixel by pixel, samples in index order
      for (int sy = ry0; sy < ry1 && !stopped_now(); ++sy)
        for (int sx = rx0; sx < rx1; ++sx)
          for (int s = s_begin; s < s_end; ++s) trace(sx, sy, s, true);
    } else {
      for (int s = s_begin; s < s_end && !stopped_now(); ++s) {
        for (int sy = ry0; sy < ry1; ++sy) {
          for (int sx = rx0; sx < rx1; ++sx) trace(sx, sy, s, sx >= x0 && sx < x1 && sy >= y0 && sy < y1);
        }
      }
    }
    flush();
    if (state.wavefront) wave_flush();
    const int done = ++tiles_done;
    if (options.progress && progress_mutex.try_lock()) {
      const auto now = Clock::now();
      const double fraction = (double(s_begin) + double(done) / tile_count * (s_end - s_begin)) / rs.spp;
      if (now - last_report > std::chrono::milliseconds(100)) {
        last_report = now;
        options.progress(fraction);
      }
      progress_mutex.unlock();
    }
  };

  const int threads = options.threads > 0 ? options.threads : tbb::task_arena::automatic;
  tbb::task_arena arena(threads);
  int spp_done = 0;
  if (options.resume_film && options.resume_spp > 0) {
    film = *options.resume_film;
    spp_done = std::min(options.resume_spp, rs.spp);
  }
  Film kept;  // the film before the current pass (when it holds samples), restored if the pass is abandoned
  int pass = 1;
  while (spp_done < rs.spp) {
    if (options.stop && options.stop->load() >= 1) break;
    const int size = options.pass_spp > 0 ? options.pass_spp : pass;
    s_begin = spp_done;
    s_end = int(std::min<int64_t>(rs.spp, int64_t(spp_done) + size));
    if (options.stop && spp_done > 0) kept = film;
    tiles_done = 0;
    const auto pass_start = Clock::now();
    arena.execute([&] { tbb::parallel_for(0, tile_count, render_tile); });
    if (stopped_now()) {
      // the unfinished pass is dropped
      film = spp_done > 0 ? std::move(kept) : Film(film.width(), film.height(), options.track_variance, options.aovs);
      break;
    }
    spp_done = s_end;
    ++out.passes;
    // the next pass: twice this one, but no longer than about pass_seconds at this one's pace
    const double seconds = std::max(1e-6, std::chrono::duration<double>(Clock::now() - pass_start).count());
    const double fits = double(s_end - s_begin) * options.pass_seconds / seconds;
    pass = int(std::clamp(std::min(2.0 * (s_end - s_begin), fits), 1.0, double(1 << 20)));
    if (options.on_pass) options.on_pass(film, spp_done);
  }
  out.spp_done = spp_done;
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (ThreadState& s : states) {
    out.counts += s.counts;
    if (s.recorder) out.rays.push_back(std::move(*s.recorder));
  }
  if (options.progress) options.progress(double(spp_done) / rs.spp);
  return out;
}

}  // namespace lancer
