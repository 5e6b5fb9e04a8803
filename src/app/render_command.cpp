// `lancer render`: load (or build the default scene), apply overrides, render, write images.
#include "app/commands.h"
#include "app/compare_options.h"
#include "app/interrupt.h"
#include "app/limits.h"
#include "app/progress_bar.h"
#include "lancer/core/error.h"
#include "lancer/core/hash.h"
#include "lancer/core/version.h"
#include "lancer/io/environment_loader.h"
#include "lancer/io/image_reader.h"
#include "lancer/io/image_writer.h"
#include "lancer/io/scene_json.h"
#include "lancer/io/scene_loader.h"
#include "lancer/render/renderer.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <memory>
#include <optional>

namespace lancer::app {
namespace {

struct RenderArgs {
  std::string scene;
  std::vector<std::string> outputs;
  std::optional<int> spp, width, height, max_depth;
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
  std::optional<float> aperture, focus_distance;
  std::vector<double> shutter;
  int tile_size = 16;
  GltfOptions gltf;
  bool variance = false;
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
  std::string env;             // environment: an image path or R,G,B
  std::optional<float> env_scale, env_rotate;
};

/// --env PATH or --env R,G,B (or one grey number), with --env-scale and --env-rotate, over the
/// scene's own environment.
void apply_environment(const RenderArgs& a, Scene& scene) {
  if (!a.env.empty()) {
    float r = 0, g = 0, b = 0;
    char tail = 0;
    const int n = std::sscanf(a.env.c_str(), "%f,%f,%f%c", &r, &g, &b, &tail);
    const std::filesystem::path path(a.env);
    if ((n == 3 || n == 1) && !std::filesystem::exists(path)) {
      if (n == 1) g = b = r;
      if (!(r >= 0 && g >= 0 && b >= 0) || !std::isfinite(r + g + b)) {
        throw UsageError(fmt::format("--env {}: radiance must be finite and >= 0", a.env));
      }
      scene.environment = constant_environment(Rgb(r, g, b));
    } else {
      scene.environment = load_environment_image(a.env);
    }
  }
  if (a.env_scale || a.env_rotate) {
    if (!scene.environment.enabled) throw UsageError("--env-scale and --env-rotate need an environment (--env, or the scene's own)");
    if (a.env_scale) scene.environment.scale = *a.env_scale;
    if (a.env_rotate) scene.environment.rotate_y_degrees = *a.env_rotate;
  }
}

// settings that must match between a partial render and its resumption
const char* const resume_keys[] = {"lancer:scene", "lancer:scene_hash", "lancer:spp", "lancer:seed", "lancer:max_depth",
                                   "lancer:sampler", "lancer:filter", "lancer:filter_radius", "lancer:light_samples",
                                   "lancer:light_sampling", "lancer:width", "lancer:height", "lancer:shutter", "lancer:crop"};

std::string as_text(const MetadataValue& v) {
  if (const int* i = std::get_if<int>(&v)) return std::to_string(*i);
  if (const float* f = std::get_if<float>(&v)) return fmt::format("{}", *f);
  return std::get<std::string>(v);
}

/// FNV-1a of a file's bytes, so pieces of a split render can be checked to come from one scene.
std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return fmt::format("{:016x}", fnv1a_64(bytes.str()));
}

/// out.%04d.exr -> out.0007.exr
std::string frame_name(const std::string& pattern, int frame) {
  if (pattern.find('%') == std::string::npos) return pattern;
  char buf[4096];
  std::snprintf(buf, sizeof buf, pattern.c_str(), frame);
  return buf;
}

std::string mega(uint64_t n) { return fmt::format("{:.2f}M", double(n) * 1e-6); }

int render_frame(const RenderArgs& a, std::optional<double> frame_time, const std::vector<std::string>& outputs);

int run_render(const RenderArgs& a) {
  // one frame, or a range of frames (--frame, --frames, --time); names may carry %04d
  std::vector<std::pair<std::optional<double>, int>> frames;
  if (!a.frames.empty()) {
    int f0 = 0, f1 = -1;
    if (std::sscanf(a.frames.c_str(), "%d-%d", &f0, &f1) != 2 || f1 < f0) throw UsageError("--frames takes A-B with A <= B");
    for (int f = f0; f <= f1; ++f) frames.push_back({f / a.fps, f});
    for (const auto& out : a.outputs)
      if (out.find('%') == std::string::npos) throw UsageError("--frames needs an output name with a frame pattern (out.%04d.exr)");
  } else if (a.frame) {
    frames.push_back({*a.frame / a.fps, *a.frame});
  } else {
    frames.push_back({a.time, 0});
  }
  int status = 0;
  for (const auto& [time, frame] : frames) {
    std::vector<std::string> outputs;
    for (const auto& out : a.outputs) outputs.push_back(frame_name(out, frame));
    status = std::max(status, render_frame(a, time, outputs));
  }
  return status;
}

int render_frame(const RenderArgs& a, std::optional<double> frame_time, const std::vector<std::string>& outputs) {
  for (const auto& out : outputs) check_output_path(out);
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
  GltfOptions gltf = a.gltf;
  if (shutter.size() == 2) {
    gltf.shutter_open = shutter[0];
    gltf.shutter_close = shutter[1];
  } else if (frame_time) {
    gltf.shutter_open = gltf.shutter_close = *frame_time;  // glTF animations at the frame's time
  }
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = a.scene.empty() ? default_scene() : load_scene(a.scene, gltf);
  RenderSettings& rs = scene.render;
  if (a.spp) rs.spp = *a.spp;
  if (a.width) rs.width = *a.width;
  if (a.height) rs.height = *a.height;
  if (a.max_depth) rs.max_depth = *a.max_depth;
  if (a.seed) rs.seed = *a.seed;
  if (shutter.size() == 2) {
    rs.shutter_open = shutter[0];
    rs.shutter_close = shutter[1];
  }
  if (frame_time && a.shutter.empty()) {
    // the scene's own shutter length, centred on the frame's time
    const double length = rs.shutter_close - rs.shutter_open;
    rs.shutter_open = *frame_time - 0.5 * length;
    rs.shutter_close = *frame_time + 0.5 * length;
  }
  apply_environment(a, scene);
  if (a.aperture) scene.camera.aperture_radius = *a.aperture;
  if (a.focus_distance) scene.camera.focus_distance = *a.focus_distance;
  if (a.sampler) rs.sampler = *a.sampler;
  if (a.filter) rs.filter = *a.filter;
  if (a.filter_radius) rs.filter_radius = *a.filter_radius;
  if (a.light_samples) rs.light_samples = *a.light_samples;
  if (a.glossy_samples) rs.glossy_samples = *a.glossy_samples;
  if (a.light_sampling && !parse_light_sampling(*a.light_sampling, rs.light_sampling)) {
    throw UsageError(fmt::format("--light-sampling: unknown strategy \"{}\" (expected area or solid-angle)", *a.light_sampling));
  }
  RenderOptions options = render_options_for(rs);
  options.integrator.glossy_mis = !a.no_glossy_mis;
  options.integrator.terminator_fix = !a.no_terminator_fix;

  check_render_limits(scene, a.variance || a.compare.noise_aware);
  AccelOptions accel;
  accel.threads = a.threads;
  accel.robust = a.robust;
  scene.commit(accel);
  const double load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  options.threads = a.threads;
  options.tile_size = a.tile_size;
  options.camera_packets = !a.no_packets;
  options.track_variance = a.variance || (a.compare.noise_aware && reference);
  options.integrator.offset.fixed_epsilon = a.ray_epsilon;
  // the region: --crop X0,X1,Y0,Y1 or --tile I/N (the I-th of N horizontal bands)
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
  const int crop_x0 = options.crop_x1 > options.crop_x0 ? options.crop_x0 : 0;
  const int crop_x1 = options.crop_x1 > options.crop_x0 ? options.crop_x1 : rs.width;
  const int crop_y0 = options.crop_y1 > options.crop_y0 ? options.crop_y0 : 0;
  const int crop_y1 = options.crop_y1 > options.crop_y0 ? options.crop_y1 : rs.height;
  ImageMetadata metadata = {
      {"lancer:version", std::string(version_string())},
      {"lancer:scene", scene.source},
      {"lancer:spp", rs.spp},
      {"lancer:seed", int(rs.seed)},
      {"lancer:max_depth", rs.max_depth},
      {"lancer:sampler", std::string(sampler_name(options.sampler))},
      {"lancer:filter", std::string(filter_name(options.filter.kind))},
      {"lancer:filter_radius", options.filter.radius},
      {"lancer:light_samples", rs.light_samples},
      {"lancer:light_sampling", std::string(light_sampling_name(rs.light_sampling))},
      {"lancer:ray_epsilon", a.ray_epsilon},
      {"lancer:width", rs.width},
      {"lancer:height", rs.height},
      {"lancer:scene_hash", a.scene.empty() ? std::string("built-in") : file_hash(a.scene)},
      {"lancer:shutter", fmt::format("{},{}", rs.shutter_open, rs.shutter_close)},
      {"lancer:crop", fmt::format("{},{},{},{}", crop_x0, crop_x1, crop_y0, crop_y1)},
  };
  std::string exr_output;
  for (const auto& out : outputs)
    if (exr_output.empty() && image_kind_for(out) == ImageKind::Exr) exr_output = out;
  if ((a.checkpoint > 0.0 || a.resume) && exr_output.empty()) throw UsageError("--checkpoint and --resume need an .exr output");

  // --resume: go on from a partial EXR of the same render
  Film resumed;
  if (a.resume && std::filesystem::exists(exr_output)) {
    const Image partial = read_image(exr_output);
    const auto flag = partial.metadata.find("lancer:partial");
    if (flag == partial.metadata.end() || flag->second != "1") {
      fmt::print("{} is complete: nothing to resume\n", exr_output);
      return 0;
    }
    for (const char* key : resume_keys) {
      const auto it = partial.metadata.find(key);
      const std::string have = it == partial.metadata.end() ? "(absent)" : it->second;
      for (const auto& [k, v] : metadata) {
        if (k == key && as_text(v) != have) {
          throw UsageError(fmt::format("--resume: {} has {} = {}, this render {}", exr_output, key, have, as_text(v)));
        }
      }
    }
    if (!Film::from_state(partial, resumed)) throw UsageError(fmt::format("--resume: {} holds no render state", exr_output));
    options.resume_film = &resumed;
    options.resume_spp = std::atoi(partial.metadata.at("lancer:spp_done").c_str());
    fmt::print(stderr, "resuming {} at {} of {} spp\n", exr_output, options.resume_spp, rs.spp);
  }

  auto partial_image = [&](const Film& film, int spp_done) {
    Image img = film.to_state_image();
    img.x = crop_x0, img.y = crop_y0, img.full_width = rs.width, img.full_height = rs.height;
    ImageMetadata m = metadata;
    m.push_back({"lancer:partial", 1});
    m.push_back({"lancer:spp_done", spp_done});
    return std::make_pair(img, m);
  };
  auto last_checkpoint = std::chrono::steady_clock::now();
  if (a.checkpoint > 0.0) {
    options.on_pass = [&](const Film& film, int spp_done) {
      const auto now = std::chrono::steady_clock::now();
      if (spp_done >= rs.spp || std::chrono::duration<double>(now - last_checkpoint).count() < a.checkpoint) return;
      last_checkpoint = now;
      const auto [img, m] = partial_image(film, spp_done);
      write_image(exr_output, img, m, 0.0f);
    };
  }

  install_interrupt_handlers();
  options.stop = &stop_flag();
  ProgressBar bar(a.progress == "json" ? ProgressBar::Mode::Json : a.progress == "none" ? ProgressBar::Mode::None : ProgressBar::Mode::Bar);
  if (bar.enabled()) options.progress = [&bar](double f) { bar.update(f); };
  RenderOutput result;
  {
    GraceWatchdog watchdog(std::chrono::milliseconds(int64_t(a.grace * 1000.0)));
    result = render_image(scene, options);
  }
  bar.finish();

  if (result.spp_done < rs.spp) {
    // interrupted: keep what the finished passes hold, marked partial, and exit 128 + signal
    const int sig = received_signal();
    if (result.spp_done > 0) {
      const auto [img, m] = partial_image(result.film, result.spp_done);
      for (const auto& out : outputs) {
        if (image_kind_for(out) == ImageKind::Exr) write_image(out, img, m, a.exposure);
        else write_image(out, result.film.to_image(), m, a.exposure);
      }
    }
    fmt::print(stderr, "interrupted: {} of {} spp rendered{}\n", result.spp_done, rs.spp,
               result.spp_done > 0 ? "; the partial image was written (lancer:partial = 1, --resume goes on)" : "");
    return 128 + (sig ? sig : 2);
  }
  metadata.push_back({"lancer:render_time", float(result.seconds)});
  Image image = result.film.to_image();
  image.x = result.x0;
  image.y = result.y0;
  image.full_width = rs.width;
  image.full_height = rs.height;
  for (const auto& out : outputs) write_image(out, image, metadata, a.exposure);

  const RayCounts& c = result.counts;
  if (a.progress == "json") {
    fmt::print(stderr, "{{\"progress\": 1.0, \"elapsed_s\": {:.3f}, \"rays\": {}, \"camera_rays\": {}, \"shadow_rays\": {}}}\n",
               result.seconds, c.total(), c.camera, c.shadow);
  }
  // with --json the figures own stdout; the summary goes to stderr
  fmt::print(a.compare.json ? stderr : stdout, "{}x{}, {} spp, load+build {:.2f} s, render {:.2f} s, rays: camera {}, shadow {}, reflection {}, "
             "refraction {} ({:.1f} Mrays/s)\n",
             rs.width, rs.height, rs.spp, load_seconds, result.seconds, mega(c.camera), mega(c.shadow),
             mega(c.reflection), mega(c.refraction), double(c.total()) * 1e-6 / result.seconds);
  if (c.truncated_weight > 1e-3 * double(c.camera)) {  // more than 0.1 % of the image's weight
    fmt::print(stderr, "note: rays cut by --max-depth {} (or below weight {}) carried {:.3g} % of the camera rays' weight\n",
               rs.max_depth, options.integrator.min_weight, 100.0 * c.truncated_weight / double(c.camera));
  }
  if (c.nonfinite_samples > 0) {
    fmt::print(stderr, "warning: {} samples had NaN/Inf radiance and were replaced by black\n", c.nonfinite_samples);
  }
  if (reference) {
    image.metadata["lancer:spp"] = std::to_string(rs.spp);
    const std::string name = outputs.empty() ? "render" : outputs.front();
    return run_comparison(image, name, *reference, a.compare_reference, a.compare);
  }
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene (the built-in Cornell box when SCENE is omitted)");
  cmd->add_option("scene", args->scene, "Scene file (.json, .gltf, .glb)");
  cmd->add_option("-o,--output", args->outputs, "Output image(s): .exr (linear float), .png/.jpg (sRGB); repeatable")
      ->default_str("render.png");
  cmd->add_option("--spp", args->spp, "Samples per pixel")->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--width", args->width, "Image width in pixels")->check(CLI::Range(1, 32768));
  cmd->add_option("--height", args->height, "Image height in pixels")->check(CLI::Range(1, 32768));
  cmd->add_option("--max-depth", args->max_depth, "Maximum specular bounces (default 8)")->check(CLI::Range(0, 100000));
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--seed", args->seed, "Random seed");
  cmd->add_option("--exposure", args->exposure, "Exposure in stops for PNG/JPEG output");
  cmd->add_option("--ray-epsilon", args->ray_epsilon,
                  "Fixed ray-origin offset in scene units (default 0: offsets from floating-point error bounds)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--sampler", args->sampler, "Sampler: regular, stratified (default), independent or sobol")
      ->check(CLI::IsMember({"regular", "stratified", "independent", "sobol"}));
  cmd->add_option("--filter", args->filter, "Pixel filter: box (default), tent, gaussian or mitchell")
      ->check(CLI::IsMember({"box", "tent", "gaussian", "mitchell"}));
  cmd->add_option("--filter-radius", args->filter_radius, "Filter radius in pixels (default: 0.5, 1, 1.5, 2 by filter)")
      ->check(CLI::Range(0.5f, 8.0f));
  cmd->add_option("--light-samples", args->light_samples, "Shadow rays per area light per shading point (default 1)")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--glossy-samples", args->glossy_samples, "Lobe rays at the first glossy hit of a path (default 4)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--no-terminator-fix", args->no_terminator_fix,
                "Shadow rays leave from the flat triangle, not from Hanika's lifted point (for comparison)");
  cmd->add_flag("--robust", args->robust, "Embree's robust (watertight) traversal, at a cost; see docs/stability.md");
  cmd->add_flag("--no-packets", args->no_packets,
                "Trace camera rays one by one instead of in 16-ray packets (same image; for measuring)");
  cmd->add_flag("--no-glossy-mis", args->no_glossy_mis,
                "Glossy lobes see area lights by lobe sampling only (no MIS with light sampling): for checking MIS");
  cmd->add_option("--crop", args->crop, "Render only pixels X0,X1,Y0,Y1 (end exclusive); EXR data window = the crop")
      ->delimiter(',');
  cmd->add_option("--tile", args->tile, "Render only the I-th of N horizontal bands, I/N (0-based: a job-array index)");
  cmd->add_option("--frame", args->frame, "Render frame F at time F / fps (scene motion, glTF animations)");
  cmd->add_option("--frames", args->frames, "Render frames A-B in one process (output names need %04d)");
  cmd->add_option("--fps", args->fps, "Frames per second for --frame/--frames (default 24)")->check(CLI::PositiveNumber);
  cmd->add_option("--time", args->time, "Render the scene at this time in seconds");
  cmd->add_option("--checkpoint", args->checkpoint, "Write the partial image (atomically) every this many seconds")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--resume", args->resume, "Go on from the partial EXR output of an interrupted or checkpointed render");
  cmd->add_option("--grace", args->grace, "Seconds a SIGINT/SIGTERM waits for the current pass (default 2)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--progress", args->progress, "Progress report: bar (on a terminal), json (lines on stderr) or none")
      ->check(CLI::IsMember({"bar", "json", "none"}));
  cmd->add_option("--shutter", args->shutter, "Shutter interval OPEN,CLOSE in seconds (motion blur)")->delimiter(',');
  cmd->add_option("--aperture", args->aperture, "Thin-lens aperture radius in scene units (0 = pinhole)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--focus-distance", args->focus_distance, "Focus distance along the view axis")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--light-sampling", args->light_sampling, "Area-light sampling: solid-angle (default) or area");
  cmd->add_option("--env", args->env,
                  "Environment light: an equirectangular image (EXR, HDR, any format OpenImageIO reads) or a radiance R,G,B");
  cmd->add_option("--env-scale", args->env_scale, "Multiplies the environment's radiance")->check(CLI::NonNegativeNumber);
  cmd->add_option("--env-rotate", args->env_rotate, "Rotates the environment about +y, in degrees");
  cmd->add_option("--tile-size", args->tile_size, "Tile side in pixels (the image does not depend on it)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--scene", args->gltf.scene, "glTF: the scene index to render (default: the file's default scene)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--camera", args->gltf.camera, "glTF: camera name or index (default: the first camera in the scene)");
  cmd->add_flag("!--no-default-lights", args->gltf.default_lights,
                "glTF: do not add the default light rig to files without lights or emissive surfaces");
  cmd->add_flag("--ignore-required-extensions", args->gltf.ignore_required_extensions,
                "glTF: render files whose extensionsRequired lists unsupported extensions (with a warning each)");
  cmd->add_flag("--variance", args->variance,
                "Also write variance.R/G/B channels (variance of each pixel's mean) into EXR outputs");
  cmd->add_option("--compare", args->compare_reference,
                  "Compare the render against this reference image and exit 0/1 by the thresholds below");
  add_compare_options(cmd, args->compare);
  return [args] {
    if (args->outputs.empty() && args->compare_reference.empty()) args->outputs.push_back("render.png");
    return run_render(*args);
  };
}

}  // namespace lancer::app
