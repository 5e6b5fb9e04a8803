// One frame of `lancer render`: outputs checked first, scene loaded and overridden, rendered in
// growing passes that a signal can stop, written atomically, summarised.
#include "app/render_frame.h"

#include "app/interrupt.h"
#include "app/limits.h"
#include "app/output_options.h"
#include "app/progress_bar.h"
#include "app/render_setup.h"
#include "app/resume.h"
#include "lancer/core/error.h"
#include "lancer/core/hash.h"
#include "lancer/core/log.h"
#include "lancer/core/version.h"
#include "lancer/io/image_reader.h"
#include "lancer/io/image_writer.h"
#include "lancer/io/scene_loader.h"
#include "lancer/render/renderer.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lancer::app {
namespace {

/// FNV-1a of a file's bytes: pieces of a split render, and resumed renders, come from one scene.
std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return fmt::format("{:016x}", fnv1a_64(bytes.str()));
}

/// The scene file by its canonical path: "s.json" and "/abs/dir/s.json" are the same scene.
std::string canonical_scene_path(const std::string& path) {
  if (path.empty()) return "built-in";
  std::error_code ec;
  const auto p = std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec);
  return ec ? path : p.string();
}

std::string mega(uint64_t n) { return fmt::format("{:.2f}M", double(n) * 1e-6); }

bool is_native(const std::string& scene) {
  std::string ext = std::filesystem::path(scene).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return scene.empty() || ext == ".json";
}

/// The pixel region to render: --crop X0,X1,Y0,Y1 or --tile I/N (the I-th of N horizontal bands).
void set_region(const RenderArgs& a, const RenderSettings& rs, RenderOptions& options) {
  if (!a.crop.empty()) {
    if (a.crop.size() != 4 || a.crop[0] < 0 || a.crop[1] > rs.width || a.crop[0] >= a.crop[1] || a.crop[2] < 0 ||
        a.crop[3] > rs.height || a.crop[2] >= a.crop[3]) {
      throw UsageError(fmt::format("--crop X0,X1,Y0,Y1 must be non-empty pixel bounds inside the {}x{} image", rs.width, rs.height));
    }
    options.crop_x0 = a.crop[0], options.crop_x1 = a.crop[1], options.crop_y0 = a.crop[2], options.crop_y1 = a.crop[3];
  } else if (!a.tile.empty()) {
    int i = -1, n = 0;
    if (std::sscanf(a.tile.c_str(), "%d/%d", &i, &n) != 2 || n < 1 || i < 0 || i >= n || n > rs.height) {
      throw UsageError(fmt::format("--tile I/N needs 0 <= I < N <= image height ({}), got \"{}\"", rs.height, a.tile));
    }
    options.crop_x0 = 0, options.crop_x1 = rs.width;
    options.crop_y0 = int(int64_t(i) * rs.height / n), options.crop_y1 = int(int64_t(i + 1) * rs.height / n);
  }
}

}  // namespace

int render_frame(const RenderArgs& a, std::optional<double> frame_time, const std::vector<std::string>& outputs) {
  const bool quiet = a.verbosity == Verbosity::Quiet, verbose = a.verbosity == Verbosity::Verbose;
  if (quiet) set_warnings_enabled(false);  // the loaders' warnings too
  // every output is checked before anything is loaded or rendered
  for (const auto& out : outputs) check_output_path(out);
  if (!a.compare.diff.empty()) check_output_path(a.compare.diff);
  std::string exr_output;
  for (const auto& out : outputs)
    if (exr_output.empty() && image_kind_for(out) == ImageKind::Exr) exr_output = out;
  if ((a.checkpoint > 0.0 || a.resume) && exr_output.empty()) throw UsageError("--checkpoint and --resume need an .exr output");
  const uint8_t aovs = uint8_t((a.aov.empty() ? 0 : parse_aov_list(a.aov)) | (a.alpha ? aov::alpha : 0));
  if ((aovs & ~aov::alpha) && exr_output.empty()) throw UsageError("--aov needs an .exr output (the AOVs are EXR channels)");
  check_output_options(a, outputs);
  std::optional<Image> reference;
  if (!a.compare_reference.empty()) reference = read_image(a.compare_reference);

  if (!a.shutter.empty() && (a.shutter.size() != 2 || !(a.shutter[1] >= a.shutter[0]))) {
    throw UsageError("--shutter takes OPEN,CLOSE in seconds with OPEN <= CLOSE");
  }
  // a frame time centres the shutter interval (of --shutter's length) on it
  std::vector<double> shutter = a.shutter;
  if (frame_time && shutter.size() == 2) {
    const double length = shutter[1] - shutter[0];
    shutter = {*frame_time - 0.5 * length, *frame_time + 0.5 * length};
  }
  const GltfOptions gltf = gltf_options_for(a, shutter, frame_time);
  const bool native = is_native(a.scene);
  if (native) check_native_scene_choices(a, a.scene);
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = a.scene.empty() ? default_scene(a.sets) : load_scene(a.scene, gltf, a.sets);
  const auto t_read = std::chrono::steady_clock::now();
  apply_render_overrides(scene, a, shutter, frame_time);
  const RenderSettings& rs = scene.render;
  RenderOptions options = render_options_for(rs);
  options.integrator.glossy_mis = !a.no_glossy_mis;
  options.integrator.terminator_fix = !a.no_terminator_fix;

  const SceneSummary summary = scene.summary();
  if (!quiet && scene.lights.empty() && summary.emitters == 0 && !scene.environment.enabled) {
    fmt::print(stderr, "warning: {} has no lights and no emissive surfaces: only the background will show{}\n",
               a.scene.empty() ? "the scene" : a.scene,
               native ? "" : " (--no-default-lights turned off the default studio environment)");
  }
  check_render_limits(scene, a.variance || a.compare.noise_aware, aovs);
  AccelOptions accel;
  accel.threads = a.threads;
  accel.robust = a.robust;
  const auto t_commit = std::chrono::steady_clock::now();
  scene.commit(accel);
  const auto t_done = std::chrono::steady_clock::now();
  const double load_seconds = std::chrono::duration<double>(t_done - t0).count();
  if (verbose) {
    const auto secs = [](auto from, auto to) { return std::chrono::duration<double>(to - from).count(); };
    fmt::print(stderr, "load: read {:.3f} s (scene file, meshes, images), checks {:.3f} s, commit {:.3f} s "
               "(of which Embree builds {:.3f} s)\n", secs(t0, t_read), secs(t_read, t_commit), secs(t_commit, t_done),
               scene.accel().build_seconds());
  }

  options.threads = a.threads;
  options.tile_size = a.tile_size;
  options.camera_packets = !a.no_packets;
  options.wavefront = a.integrator == "wavefront";
  options.track_variance = a.variance || (a.compare.noise_aware && reference);
  options.aovs = aovs;
  options.integrator.offset.fixed_epsilon = a.ray_epsilon;
  set_region(a, rs, options);
  const int crop_x0 = options.crop_x1 > options.crop_x0 ? options.crop_x0 : 0;
  const int crop_x1 = options.crop_x1 > options.crop_x0 ? options.crop_x1 : rs.width;
  const int crop_y0 = options.crop_y1 > options.crop_y0 ? options.crop_y0 : 0;
  const int crop_y1 = options.crop_y1 > options.crop_y0 ? options.crop_y1 : rs.height;
  // the --set overrides that change the scene (render.spp is checked as lancer:spp, and may grow)
  std::string overrides;
  for (const auto& s : a.sets)
    if (s.rfind("render.spp=", 0) != 0) overrides += (overrides.empty() ? "" : "; ") + s;
  ImageMetadata metadata = {
      {"lancer:version", std::string(version_string())},
      {"lancer:scene", scene.source},
      {"lancer:scene_path", canonical_scene_path(a.scene)},
      {"lancer:scene_hash", a.scene.empty() ? std::string("built-in") : file_hash(a.scene)},
      {"lancer:scene_options", native ? std::string("native")
                                      : fmt::format("scene {} camera \"{}\" default_lights {} ignore_required {}", gltf.scene,
                                                    gltf.camera, int(gltf.default_lights), int(gltf.ignore_required_extensions))},
      {"lancer:overrides", overrides.empty() ? std::string("none") : overrides},
      {"lancer:camera", camera_text(scene.camera)},
      {"lancer:environment", environment_text(scene.environment)},
      {"lancer:spp", rs.spp},
      {"lancer:seed", int(rs.seed)},
      {"lancer:max_depth", rs.max_depth},
      {"lancer:split_depth", rs.split_depth},
      {"lancer:sampler", std::string(sampler_name(options.sampler))},
      {"lancer:filter", std::string(filter_name(options.filter.kind))},
      {"lancer:filter_radius", options.filter.radius},
      {"lancer:light_samples", rs.light_samples},
      {"lancer:light_sampling", std::string(light_sampling_name(rs.light_sampling))},
      {"lancer:glossy_samples", rs.glossy_samples},
      {"lancer:integrator", fmt::format("glossy_mis {} terminator_fix {} robust {} packets {}", int(!a.no_glossy_mis),
                                        int(!a.no_terminator_fix), int(a.robust), int(!a.no_packets))},
      {"lancer:ray_epsilon", a.ray_epsilon},
      {"lancer:width", rs.width},
      {"lancer:height", rs.height},
      {"lancer:shutter", fmt::format("{},{}", rs.shutter_open, rs.shutter_close)},
      {"lancer:crop", fmt::format("{},{},{},{}", crop_x0, crop_x1, crop_y0, crop_y1)},
      {"lancer:variance", int(options.track_variance)},
      {"lancer:aov", aov_list_text(aovs)},
  };
  if (verbose) {
    fmt::print(stderr, "scene {}: {} shapes, {} triangles, {} lights, {} emitters; {}x{}, {} spp, sampler {}, max depth {}\n",
               scene.source, summary.shapes, summary.triangles, summary.lights, summary.emitters, rs.width, rs.height,
               rs.spp, sampler_name(options.sampler), rs.max_depth);
    fmt::print(stderr, "camera {}\n", camera_text(scene.camera));
  }

  // --resume: go on from the EXR output of an earlier render of the same scene and settings
  ResumePlan plan;
  if (a.resume) {
    const bool prefix_stable = options.sampler == SamplerKind::Sobol || options.sampler == SamplerKind::Independent;
    plan = plan_resume(exr_output, metadata, rs.spp, prefix_stable);
    if (!plan.message.empty() && !quiet) fmt::print(stderr, "{}\n", plan.message);
    if (plan.action == ResumePlan::Action::Done) return 0;
    if (plan.action == ResumePlan::Action::Continue) {
      options.resume_film = &plan.film;
      options.resume_spp = plan.spp_done;
    }
  }

  // EXR outputs hold the film's raw sums (state.*), so that --resume can take them further
  auto state_image = [&](const Film& film, int spp_done, bool partial) {
    Image img = exr_output.empty() ? film.to_image() : film.to_state_image();
    img.x = crop_x0, img.y = crop_y0, img.full_width = rs.width, img.full_height = rs.height;
    ImageMetadata m = metadata;
    if (partial) {
      m.push_back({"lancer:partial", 1});
      m.push_back({"lancer:spp_done", spp_done});
    }
    return std::make_pair(img, m);
  };
  auto last_checkpoint = std::chrono::steady_clock::now();
  if (a.checkpoint > 0.0) {
    options.on_pass = [&](const Film& film, int spp_done) {
      const auto now = std::chrono::steady_clock::now();
      if (spp_done >= rs.spp || std::chrono::duration<double>(now - last_checkpoint).count() < a.checkpoint) return;
      last_checkpoint = now;
      const auto [img, m] = state_image(film, spp_done, true);
      write_image(exr_output, img, m, 0.0f);
    };
  }

  install_interrupt_handlers();
  options.stop = &stop_flag();
  const ProgressBar::Mode mode = a.progress == "json" ? ProgressBar::Mode::Json
                                 : a.progress == "none" || quiet ? ProgressBar::Mode::None
                                                                 : ProgressBar::Mode::Bar;
  ProgressBar bar(mode);
  // the last line (done, or stopped with the real fraction) is printed below with the figures
  if (bar.enabled()) options.progress = [&bar](double f) { if (f < 1.0) bar.update(f); };
  RenderOutput result;
  {
    GraceWatchdog watchdog(std::chrono::milliseconds(int64_t(a.grace * 1000.0)));
    result = render_image(scene, options);
  }
  bar.finish();
  if (verbose) {
    fmt::print(stderr, "{} passes in {:.2f} s\n", result.passes, result.seconds);
    if (!result.note.empty()) fmt::print(stderr, "{}\n", result.note);
    if (result.counts.recursive_paths > 0) {
      fmt::print(stderr, "wavefront integrator: {} samples with glossy bounces rendered by the recursive integrator\n",
                 result.counts.recursive_paths);
    }
  }

  if (result.spp_done < rs.spp) {
    // stopped: keep what the finished passes hold, marked partial, and exit 128 + signal
    const int sig = received_signal();
    if (result.spp_done > 0) {
      const auto [img, m] = state_image(result.film, result.spp_done, true);
      for (const auto& out : outputs) write_image(out, img, m, output_format(a, out, img));
    }
    if (a.progress == "json") {
      fmt::print(stderr, "{{\"progress\": {:.6f}, \"interrupted\": true, \"spp_done\": {}, \"spp\": {}, \"elapsed_s\": {:.3f}}}\n",
                 double(result.spp_done) / rs.spp, result.spp_done, rs.spp, result.seconds);
    }
    if (!quiet) {
      fmt::print(stderr, "interrupted: {} of {} spp rendered{}\n", result.spp_done, rs.spp,
                 result.spp_done > 0 ? "; the partial image was written (lancer:partial = 1, --resume goes on)" : "");
    }
    return 128 + (sig ? sig : 2);
  }
  auto [image, final_metadata] = state_image(result.film, rs.spp, false);
  final_metadata.push_back({"lancer:render_time", float(result.seconds)});
  for (const auto& out : outputs) write_image(out, image, final_metadata, output_format(a, out, image));

  const RayCounts& c = result.counts;
  if (a.progress == "json") {
    fmt::print(stderr, "{{\"progress\": 1.0, \"elapsed_s\": {:.3f}, \"rays\": {}, \"camera_rays\": {}, \"shadow_rays\": {}}}\n",
               result.seconds, c.total(), c.camera, c.shadow);
  }
  if (!quiet) {
    // with --json the figures own stdout; the summary goes to stderr
    fmt::print(a.compare.json ? stderr : stdout, "{}x{}, {} spp, load+build {:.2f} s, render {:.2f} s, rays: camera {}, shadow {}, "
               "reflection {}, refraction {} ({:.1f} Mrays/s)\n",
               rs.width, rs.height, rs.spp, load_seconds, result.seconds, mega(c.camera), mega(c.shadow),
               mega(c.reflection), mega(c.refraction), double(c.total()) * 1e-6 / result.seconds);
    if (c.truncated_weight > 1e-3 * double(c.camera)) {  // more than 0.1 % of the image's weight
      fmt::print(stderr, "note: rays cut by --max-depth {} (or below weight {}) carried {:.3g} % of the camera rays' weight\n",
                 rs.max_depth, options.integrator.min_weight, 100.0 * c.truncated_weight / double(c.camera));
    }
  }
  if (c.nonfinite_samples > 0 && !quiet) {
    fmt::print(stderr, "warning: {} samples had NaN/Inf radiance and were replaced by black\n", c.nonfinite_samples);
  }
  if (reference) {
    image.metadata["lancer:spp"] = std::to_string(rs.spp);
    image.metadata["oiio:ColorSpace"] = "Linear";  // the render itself, whatever the output files
    const std::string name = outputs.empty() ? "render" : outputs.front();
    return run_comparison(image, name, *reference, a.compare_reference, a.compare);
  }
  return 0;
}

}  // namespace lancer::app
