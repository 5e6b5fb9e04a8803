// Tiled rendering with TBB: every pixel's samples depend only on (pixel, sample, seed).
#include "lancer/render/renderer.h"

#include "lancer/scene/scene.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <mutex>

namespace lancer {
namespace {

struct ThreadState {
  RayCounts counts;
  std::vector<PendingRay> stack;
};

using Clock = std::chrono::steady_clock;

}  // namespace

RenderOutput render_image(const Scene& scene, const RenderOptions& options) {
  const RenderSettings& rs = scene.render;
  RenderOutput out;
  out.film = Film(rs.width, rs.height, options.track_variance);
  const int tile = std::max(1, options.tile_size);
  const int tiles_x = (rs.width + tile - 1) / tile;
  const int tiles_y = (rs.height + tile - 1) / tile;
  const int tile_count = tiles_x * tiles_y;

  const WhittedIntegrator integrator(scene, options.integrator);
  const CameraRays& camera = scene.camera_rays();
  tbb::enumerable_thread_specific<ThreadState> states;
  std::atomic<int> tiles_done{0};
  std::mutex progress_mutex;
  const auto start = Clock::now();
  auto last_report = start;

  auto render_tile = [&](int t) {
    ThreadState& state = states.local();
    Sampler sampler(options.sampler, rs.spp, rs.seed);
    const int x0 = (t % tiles_x) * tile, y0 = (t / tiles_x) * tile;
    const int x1 = std::min(x0 + tile, rs.width), y1 = std::min(y0 + tile, rs.height);
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        for (int s = 0; s < rs.spp; ++s) {
          sampler.start(x, y, s);
          const Vec2 jitter = sampler.get_2d();
          const Ray ray = camera.generate(float(x) + jitter.x, float(y) + jitter.y);
          const Rgb l = integrator.li(ray, state.counts, state.stack);
          if (is_finite(l)) {
            out.film.add(x, y, l);
          } else {
            ++state.counts.nonfinite_samples;
            out.film.add(x, y, Rgb(0.0f));
          }
        }
      }
    }
    const int done = ++tiles_done;
    if (options.progress && progress_mutex.try_lock()) {
      const auto now = Clock::now();
      if (now - last_report > std::chrono::milliseconds(100) || done == tile_count) {
        last_report = now;
        options.progress(double(done) / tile_count);
      }
      progress_mutex.unlock();
    }
  };

  const int threads = options.threads > 0 ? options.threads : tbb::task_arena::automatic;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(0, tile_count, render_tile);
  });
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (const ThreadState& s : states) out.counts += s.counts;
  if (options.progress) options.progress(1.0);
  return out;
}

}  // namespace lancer
