// CSV and Markdown writers for bench results.
#include "app/bench/bench_output.h"

#include <fmt/format.h>

#include <algorithm>

namespace lancer::app {
namespace {

std::string mega(uint64_t n) { return fmt::format("{:.2f}", double(n) * 1e-6); }

std::string seconds_range(const Timing& t) { return fmt::format("{:.3f} ({:.3f}–{:.3f})", t.median, t.min, t.max); }

/// Rows of one scene grouped by strategy, in first-seen order.
std::vector<std::pair<Strategy, std::vector<const BenchRow*>>> by_strategy(const SceneBench& s) {
  std::vector<std::pair<Strategy, std::vector<const BenchRow*>>> groups;
  for (const BenchRow& r : s.rows) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first.label() == r.strategy.label(); });
    if (it == groups.end()) groups.push_back({r.strategy, {&r}});
    else it->second.push_back(&r);
  }
  return groups;
}

double mrays(uint64_t rays, const Timing& t) { return t.median > 0.0 ? double(rays) * 1e-6 / t.median : 0.0; }

}  // namespace

std::string bench_csv(const std::vector<SceneBench>& scenes) {
  std::string out =
      "scene,sampler,light_sampling,threads,spp,repeats,seconds_median,seconds_min,seconds_max,camera_rays,shadow_rays,"
      "reflection_rays,refraction_rays,mrays_per_s,rmse,relmse,width,height,reference\n";
  for (const SceneBench& s : scenes) {
    for (const BenchRow& r : s.rows) {
      out += fmt::format("{},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{},{},{},{},{:.3f},{:.6g},{:.6g},{},{},{}\n", s.name,
                         r.strategy.sampler, r.strategy.light_sampling, r.strategy.threads, r.spp, r.repeats, r.seconds.median,
                         r.seconds.min, r.seconds.max, r.camera, r.shadow, r.reflection, r.refraction, r.mrays_per_second(),
                         r.rmse, r.relmse, s.width, s.height, s.reference_path);
    }
  }
  return out;
}

std::string trace_csv(const std::vector<TraceRow>& rows) {
  std::string out =
      "scene,accel,threads,spp,triangles,build_s,bvh_bytes,render_s,render_single_camera_rays_s,rays,render_mrays_per_s,replay_s,replay_mrays_per_s,ratio,"
      "camera_rays,camera_single_mrays_per_s,camera_packet16_mrays_per_s,shadow_rays,shadow_single_mrays_per_s,"
      "shadow_packet16_mrays_per_s\n";
  for (const TraceRow& r : rows) {
    out += fmt::format("{},{},{},{},{},{:.4f},{:.0f},{:.4f},{:.4f},{},{:.3f},{:.4f},{:.3f},{:.3f},{},{:.3f},{:.3f},{},{:.3f},{:.3f}\n",
                       r.scene, r.accel, r.threads, r.spp, r.triangles, r.build_seconds, r.bvh_bytes, r.render.median,
                       r.render_single.median,
                       r.rays, r.render_mrays(), r.replay.median, r.replay_mrays(),
                       r.replay_mrays() > 0.0 ? r.render_mrays() / r.replay_mrays() : 0.0, r.camera_rays,
                       mrays(r.camera_rays, r.camera_single), mrays(r.camera_rays, r.camera_packet), r.shadow_rays,
                       mrays(r.shadow_rays, r.shadow_single), mrays(r.shadow_rays, r.shadow_packet));
  }
  return out;
}

std::string bench_markdown(const std::vector<SceneBench>& scenes, double target, const std::string& plot_dir) {
  std::string out;
  for (const SceneBench& s : scenes) {
    out += fmt::format("### {}\n\n", s.name);
    out += fmt::format("`{}`, {}×{}, {} triangles, load + BVH build {:.2f} s. Reference: {}", s.scene, s.width, s.height,
                       s.triangles, s.load_build_seconds, s.reference);
    if (s.reference_noise_relmse > 0.0) out += fmt::format(" (its own noise: relMSE ≈ {:.2g})", s.reference_noise_relmse);
    out += ".\n\n";
    if (!plot_dir.empty()) out += fmt::format("![relMSE against time, {}]({}/{}.svg)\n\n", s.name, plot_dir, s.name);
    out += "| strategy | spp | seconds: median (min–max) | Mrays | camera | shadow | refl. | refr. | Mrays/s | RMSE | relMSE |\n";
    out += "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const BenchRow& r : s.rows) {
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.1f} | {:.4g} | {:.4g} |\n", r.strategy.label(), r.spp,
                         seconds_range(r.seconds), mega(r.total_rays()), mega(r.camera), mega(r.shadow), mega(r.reflection),
                         mega(r.refraction), r.mrays_per_second(), r.rmse, r.relmse);
    }
    out += fmt::format("\n| strategy | slope of log relMSE / log time | time to relMSE {:.3g} |\n| --- | ---: | ---: |\n", target);
    for (const auto& [strategy, rows] : by_strategy(s)) {
      const ConvergenceFit fit = fit_convergence(rows, target);
      if (!fit.valid) {
        out += fmt::format("| {} | – | – |\n", strategy.label());
        continue;
      }
      std::string t = fmt::format("{:.3f} s", fit.time_to_target);
      if (fit.upper_bound) t = fmt::format("≤ {} (fastest run)", t);
      if (fit.extrapolated) t = fit.time_to_target > 0.0 ? fmt::format("≈ {} (extrapolated)", t) : "not reached";
      out += fmt::format("| {} | {:.2f} | {} |\n", strategy.label(), fit.slope, t);
    }
    out += "\n";
  }
  return out;
}

std::string trace_markdown(const std::vector<TraceRow>& rows) {
  std::string out =
      "| scene | BVH | threads | spp | triangles | build s | BVH MB (B/tri) | render s: packets / single | Mrays | render Mrays/s | "
      "replay Mrays/s | render / replay | replay camera 1 → 16 Mrays/s | replay shadow 1 → 16 Mrays/s |\n"
      "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const TraceRow& r : rows) {
    const double c1 = mrays(r.camera_rays, r.camera_single), c16 = mrays(r.camera_rays, r.camera_packet);
    const double s1 = mrays(r.shadow_rays, r.shadow_single), s16 = mrays(r.shadow_rays, r.shadow_packet);
    const std::string per_tri = r.triangles >= 1000 ? fmt::format(" ({:.0f})", r.bvh_bytes / double(r.triangles)) : "";
    out += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.1f}{} | {:.3f} / {:.3f} ({:+.0f} %) | {} | {:.1f} | {:.1f} | {:.2f} | "
                       "{:.1f} → {:.1f} ({:.2f}×) | {:.1f} → {:.1f} ({:.2f}×) |\n",
                       r.scene, r.accel, r.threads, r.spp, r.triangles, r.build_seconds, r.bvh_bytes / (1024.0 * 1024.0), per_tri,
                       r.render.median, r.render_single.median,
                       r.render_single.median > 0.0 ? 100.0 * (r.render.median / r.render_single.median - 1.0) : 0.0, mega(r.rays), r.render_mrays(), r.replay_mrays(),
                       r.replay_mrays() > 0.0 ? r.render_mrays() / r.replay_mrays() : 0.0, c1, c16, c1 > 0.0 ? c16 / c1 : 0.0,
                       s1, s16, s1 > 0.0 ? s16 / s1 : 0.0);
  }
  // thread speed-up: the same scene and BVH measured with 1 thread and with more
  std::string speedup;
  for (const TraceRow& one : rows) {
    if (one.threads != 1) continue;
    for (const TraceRow& many : rows) {
      if (many.scene != one.scene || many.accel != one.accel || many.threads <= 1 || many.render.median <= 0.0) continue;
      speedup += fmt::format("| {} | {:.3f} | {} | {:.3f} | {:.2f}× |\n", one.scene, one.render.median, many.threads,
                             many.render.median, one.render.median / many.render.median);
    }
  }
  if (!speedup.empty()) {
    out += "\n| scene | render s, 1 thread | threads | render s | speed-up |\n| --- | ---: | ---: | ---: | ---: |\n" + speedup;
  }
  return out;
}

}  // namespace lancer::app
