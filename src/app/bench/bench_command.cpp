// `lancer bench`: speed against error over samplers, light sampling, spp and threads; with
// --trace-only, the render's own rays replayed through Embree without shading.
#include "app/bench/bench_output.h"
#include "app/bench/bench_results.h"
#include "app/bench/reference_image.h"
#include "app/commands.h"
#include "lancer/accel/ray_replay.h"
#include "lancer/compare/image_metrics.h"
#include "lancer/core/error.h"
#include "lancer/io/scene_loader.h"
#include "lancer/render/renderer.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace lancer::app {
namespace fs = std::filesystem;
namespace {

struct BenchArgs {
  std::vector<std::string> scenes;
  std::vector<std::string> references;
  std::vector<int> spp;
  std::vector<std::string> samplers, light_samplings, accels;
  std::vector<int> threads{0};
  int repeat = 3;
  std::string integrator = "whitted";
  std::optional<int> width, height, max_depth;
  int reference_spp = 1024;
  std::string cache;
  bool refresh_reference = false;
  double target = 1e-3;
  std::string csv, markdown, plot_dir, plot_link;
  bool trace_only = false;
};

using Clock = std::chrono::steady_clock;

AccelOptions parse_accel(const std::string& text) {
  AccelOptions a;
  std::string rest = text;
  while (!rest.empty()) {
    const size_t plus = rest.find('+');
    const std::string part = rest.substr(0, plus);
    rest = plus == std::string::npos ? "" : rest.substr(plus + 1);
    if (part == "low") a.quality = AccelOptions::Quality::Low;
    else if (part == "medium") a.quality = AccelOptions::Quality::Medium;
    else if (part == "high") a.quality = AccelOptions::Quality::High;
    else if (part == "compact") a.compact = true;
    else if (part == "robust") a.robust = true;
    else throw UsageError(fmt::format("--accel: unknown setting \"{}\" in \"{}\" (low, medium, high, +compact, +robust)", part, text));
  }
  return a;
}

struct LoadedScene {
  Scene scene;
  double load_build_seconds = 0.0;
};

LoadedScene load(const BenchArgs& a, const std::string& path, AccelOptions accel, int threads) {
  const auto t0 = Clock::now();
  LoadedScene l{load_scene(path), 0.0};
  RenderSettings& rs = l.scene.render;
  if (a.width) rs.width = *a.width;
  if (a.height) rs.height = *a.height;
  if (a.max_depth) rs.max_depth = *a.max_depth;
  accel.threads = threads;
  l.scene.commit(accel);
  l.load_build_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return l;
}

RenderOptions options_for(Scene& scene, const Strategy& st, int spp) {
  RenderSettings& rs = scene.render;
  rs.spp = spp;
  rs.sampler = st.sampler;
  if (!parse_light_sampling(st.light_sampling, rs.light_sampling)) {
    throw UsageError(fmt::format("--light-sampling: unknown strategy \"{}\" (area, solid-angle or auto)", st.light_sampling));
  }
  RenderOptions o = render_options_for(rs);
  o.threads = st.threads;
  o.wavefront = st.wavefront;
  return o;
}

std::vector<Strategy> strategies(const BenchArgs& a, const Scene& scene) {
  const std::vector<std::string> samplers = a.samplers.empty() ? std::vector<std::string>{scene.render.sampler} : a.samplers;
  const std::vector<std::string> lights =
      a.light_samplings.empty() ? std::vector<std::string>{light_sampling_name(scene.render.light_sampling)} : a.light_samplings;
  std::vector<Strategy> out;
  for (int t : a.threads)
    for (const auto& s : samplers)
      for (const auto& l : lights) out.push_back({s, l, t, a.integrator == "wavefront"});
  return out;
}

SceneBench bench_scene(const BenchArgs& a, size_t index) {
  const std::string& path = a.scenes[index];
  LoadedScene loaded = load(a, path, {}, 0);
  Scene& scene = loaded.scene;
  SceneBench sb;
  sb.scene = path;
  sb.name = fs::path(path).stem().string();
  sb.width = scene.render.width;
  sb.height = scene.render.height;
  sb.triangles = scene.summary().triangles;
  sb.load_build_seconds = loaded.load_build_seconds;
  ReferenceRequest req;
  req.given = index < a.references.size() ? a.references[index] : "";
  req.scene_path = path;
  req.spp = a.reference_spp;
  req.cache_dir = a.cache;
  req.refresh = a.refresh_reference;
  const BenchReference ref = bench_reference(scene, req);
  sb.reference = ref.description;
  sb.reference_noise_relmse = ref.noise_relmse;
  sb.reference_path = ref.path;
  const std::vector<std::string> rgb = {"R", "G", "B"};
  for (const Strategy& st : strategies(a, scene)) {
    for (int spp : a.spp) {
      BenchRow row;
      row.scene = sb.name;
      row.strategy = st;
      row.spp = spp;
      row.repeats = a.repeat;
      std::vector<double> times;
      for (int k = 0; k < a.repeat; ++k) {
        const RenderOutput out = render_image(scene, options_for(scene, st, spp));
        times.push_back(out.seconds);
        if (k == 0) {  // the image is the same every repeat (fixed seed): one error figure
          const CompareReport report = compare_images(out.film.to_image(), ref.image, rgb, 0.1);
          row.rmse = report.overall.rmse;
          row.relmse = report.overall.relmse;
          row.camera = out.counts.camera, row.shadow = out.counts.shadow;
          row.reflection = out.counts.reflection, row.refraction = out.counts.refraction;
        }
      }
      row.seconds = summarize(times);
      std::fprintf(stderr, "%s  %-36s %5d spp  %8.3f s  relMSE %.4g\n", sb.name.c_str(), st.label().c_str(), spp,
                   row.seconds.median, row.relmse);
      sb.rows.push_back(row);
    }
  }
  return sb;
}

Timing time_replay(const EmbreeAccel& accel, const std::vector<RayRecorder>& rays, ReplaySet set, int threads, int repeat,
                   uint64_t* count = nullptr) {
  std::vector<double> t;
  for (int k = 0; k < repeat; ++k) {
    const ReplayResult r = replay_rays(accel, rays, set, threads);
    t.push_back(r.seconds);
    if (count) *count = r.rays;
  }
  return summarize(t);
}

std::vector<TraceRow> trace_scene(const BenchArgs& a, const std::string& path) {
  std::vector<TraceRow> rows;
  const std::vector<std::string> accels = a.accels.empty() ? std::vector<std::string>{"medium"} : a.accels;
  const int spp = a.spp.empty() ? 4 : a.spp.front();
  for (const std::string& accel_text : accels) {
    for (int threads : a.threads) {
      LoadedScene loaded = load(a, path, parse_accel(accel_text), threads);
      Scene& scene = loaded.scene;
      Strategy st = strategies(a, scene).front();  // the first sampler and light strategy
      st.threads = threads;
      TraceRow row;
      row.scene = fs::path(path).stem().string();
      row.accel = accel_text;
      row.threads = threads;
      row.spp = spp;
      row.triangles = scene.summary().triangles;
      row.build_seconds = scene.accel().build_seconds();
      row.bvh_bytes = double(scene.accel().memory_bytes());
      std::vector<double> times, times_single;
      RayCounts counts;
      for (int k = 0; k < a.repeat; ++k) {
        RenderOptions o = options_for(scene, st, spp);
        const RenderOutput out = render_image(scene, o);
        times.push_back(out.seconds);
        counts = out.counts;
        o.camera_packets = false;
        times_single.push_back(render_image(scene, o).seconds);
      }
      row.render = summarize(times);
      row.render_single = summarize(times_single);
      row.rays = counts.total();
      RenderOptions record = options_for(scene, st, spp);
      record.record_rays = true;
      const RenderOutput recorded = render_image(scene, record);
      const EmbreeAccel& accel = scene.accel();
      uint64_t replayed = 0;
      row.replay = time_replay(accel, recorded.rays, ReplaySet::All, threads, a.repeat, &replayed);
      if (replayed != row.rays) {
        throw std::runtime_error(fmt::format("{}: recorded {} queries, the render counted {}", path, replayed, row.rays));
      }
      row.camera_single = time_replay(accel, recorded.rays, ReplaySet::Camera, threads, a.repeat, &row.camera_rays);
      row.camera_packet = time_replay(accel, recorded.rays, ReplaySet::CameraPacket, threads, a.repeat);
      row.shadow_single = time_replay(accel, recorded.rays, ReplaySet::Shadow, threads, a.repeat, &row.shadow_rays);
      row.shadow_packet = time_replay(accel, recorded.rays, ReplaySet::ShadowPacket, threads, a.repeat);
      std::fprintf(stderr, "%s  %s  %d threads  render %.1f Mrays/s  replay %.1f Mrays/s\n", row.scene.c_str(),
                   accel_text.c_str(), threads, row.render_mrays(), row.replay_mrays());
      rows.push_back(row);
    }
  }
  return rows;
}

void check_writable(const std::string& path, const char* option) {
  if (path.empty()) return;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw UsageError(fmt::format("{} {}: folder {} does not exist", option, path, parent.string()));
  }
}

int run_bench(BenchArgs& a) {
  check_writable(a.csv, "--csv");
  check_writable(a.markdown, "--markdown");
  if (!a.plot_dir.empty() && !fs::is_directory(a.plot_dir)) throw UsageError(fmt::format("--plot-dir {}: no such folder", a.plot_dir));
  if (a.references.size() > a.scenes.size()) throw UsageError("more --reference options than scenes");
  for (const std::string& s : a.samplers) {
    SamplerKind k;
    if (!parse_sampler_kind(s, k)) throw UsageError(fmt::format("--sampler: unknown sampler \"{}\"", s));
  }
  for (const std::string& l : a.light_samplings) {
    LightSampling ls;
    if (!parse_light_sampling(l, ls)) throw UsageError(fmt::format("--light-sampling: unknown strategy \"{}\" (area, solid-angle or auto)", l));
  }
  for (const std::string& acc : a.accels) parse_accel(acc);
  std::string csv, markdown;
  if (a.trace_only) {
    if (a.spp.size() > 1) throw UsageError("--trace-only takes one --spp value");
    std::vector<TraceRow> rows;
    for (const std::string& s : a.scenes) {
      std::vector<TraceRow> r = trace_scene(a, s);
      rows.insert(rows.end(), r.begin(), r.end());
    }
    csv = trace_csv(rows);
    markdown = trace_markdown(rows);
  } else {
    if (a.spp.empty()) a.spp = {1, 2, 4, 8, 16, 32};
    std::vector<SceneBench> scenes;
    for (size_t i = 0; i < a.scenes.size(); ++i) scenes.push_back(bench_scene(a, i));
    csv = bench_csv(scenes);
    markdown = bench_markdown(scenes, a.target, a.plot_dir.empty() ? "" : (a.plot_link.empty() ? a.plot_dir : a.plot_link));
    if (!a.plot_dir.empty()) {
      for (const SceneBench& s : scenes) write_text_atomic(a.plot_dir + "/" + s.name + ".svg", bench_svg(s, a.target));
    }
  }
  if (!a.csv.empty()) write_text_atomic(a.csv, csv);
  if (!a.markdown.empty()) write_text_atomic(a.markdown, markdown);
  if (a.markdown.empty()) std::fputs(markdown.c_str(), stdout);
  return 0;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Measure speed against error (or, with --trace-only, against Embree's raw traversal)");
  cmd->add_option("scenes", args->scenes, "Scene files")->required();
  cmd->add_option("--reference", args->references,
                  "Reference image per scene, in order, or \"analytic\" (default: analytic when the scene has one, else a "
                  "cached high-spp render)");
  cmd->add_option("--spp", args->spp, "Samples per pixel to measure, comma-separated (default 1,2,4,8,16,32; --trace-only: 4)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--sampler", args->samplers, "Samplers, comma-separated (default: the scene's)")->delimiter(',');
  cmd->add_option("--light-sampling", args->light_samplings, "Area-light strategies: area, solid-angle, auto (default: the scene's)")
      ->delimiter(',');
  cmd->add_option("--threads", args->threads, "Thread counts, comma-separated (0 = all cores; default 0)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--integrator", args->integrator, "whitted (default) or wavefront: the integrator of every render it times")
      ->check(CLI::IsMember({"whitted", "wavefront"}));
  cmd->add_option("--repeat", args->repeat, "Timed runs per configuration (median, min-max; default 3)")->check(CLI::Range(1, 1000));
  cmd->add_option("--width", args->width, "Image width (default: the scene's)")->check(CLI::Range(1, 32768));
  cmd->add_option("--height", args->height, "Image height (default: the scene's)")->check(CLI::Range(1, 32768));
  cmd->add_option("--max-depth", args->max_depth, "Maximum reflection and refraction bounces")->check(CLI::Range(0, 100000));
  cmd->add_option("--reference-spp", args->reference_spp, "Samples per pixel of rendered references (default 1024)")
      ->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--cache", args->cache, "Folder of cached references (default $XDG_CACHE_HOME/lancer/references)");
  cmd->add_flag("--refresh-reference", args->refresh_reference, "Render the references again even when cached");
  cmd->add_option("--target", args->target, "relMSE for the time-to-error column (default 1e-3)")->check(CLI::PositiveNumber);
  cmd->add_option("--csv", args->csv, "Write the measurements as CSV");
  cmd->add_option("--markdown", args->markdown, "Write the Markdown tables here (default: stdout)");
  cmd->add_option("--plot-dir", args->plot_dir, "Write SCENE.svg (relMSE against time, log-log) into this folder");
  cmd->add_option("--plot-link", args->plot_link, "How the Markdown links to --plot-dir (default: the folder as given)");
  cmd->add_flag("--trace-only", args->trace_only,
                "Replay the render's own rays through Embree without shading: end-to-end vs raw Mrays/s, packets vs single rays");
  cmd->add_option("--accel", args->accels, "--trace-only: BVH settings to compare, e.g. low,medium,high,medium+compact,medium+robust")
      ->delimiter(',');
  return [args] { return run_bench(*args); };
}

}  // namespace lancer::app
