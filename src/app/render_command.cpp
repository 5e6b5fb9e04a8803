// `lancer render`: the options, and the frames to render (one, --frame F, --frames A-B, --time T).
#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/render_args.h"
#include "app/render_frame.h"
#include "lancer/core/error.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>

namespace lancer::app {
namespace {

/// out.%04d.exr -> out.0007.exr
std::string frame_name(const std::string& pattern, int frame) {
  if (pattern.find('%') == std::string::npos) return pattern;
  char buf[4096];
  std::snprintf(buf, sizeof buf, pattern.c_str(), frame);
  return buf;
}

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
    if (status >= 128) break;  // stopped by a signal: no further frames
  }
  return status;
}

void add_image_options(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("-o,--output", a.outputs, "Output image(s) by extension: .exr (linear float, every channel), .tif/.hdr "
                  "(linear float RGB), .png/.jpg and every other format OpenImageIO writes (sRGB); repeatable")
      ->default_str("render.png");
  cmd->add_option("--spp", a.spp, "Samples per pixel")->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--width", a.width, "Image width in pixels (alone: the height follows the scene's aspect ratio)")
      ->check(CLI::Range(1, 32768));
  cmd->add_option("--height", a.height, "Image height in pixels (alone: the width follows the scene's aspect ratio)")
      ->check(CLI::Range(1, 32768));
  cmd->add_option("--scale", a.scale, "Multiply the image size by F (after --width/--height), e.g. 0.25 for previews")
      ->check(CLI::Range(1e-4, 1e4));
  cmd->add_option("--exposure", a.exposure, "Exposure in stops for PNG/JPEG output");
  cmd->add_option("--crop", a.crop, "Render only pixels X0,X1,Y0,Y1 (end exclusive); EXR data window = the crop")
      ->delimiter(',');
  cmd->add_option("--tile", a.tile, "Render only the I-th of N horizontal bands, I/N (0-based: a job-array index)");
  cmd->add_flag("--variance", a.variance,
                "Also write variance.R/G/B channels (variance of each pixel's mean) into EXR outputs");
  cmd->add_option("--aov", a.aov, "Also write these EXR channels, filtered like the colour: albedo (albedo.R/G/B), normal "
                  "(normal.X/Y/Z, world space), depth (Z, along the view axis), position (position.X/Y/Z), alpha (A); "
                  "comma-separated (docs/aov.md)");
  cmd->add_flag("--alpha", a.alpha, "Also write an alpha channel A: the share of the pixel's samples that hit a surface");
  cmd->add_flag("--half", a.half, "EXR outputs: colour and AOVs as half floats (the render state stays float)");
  cmd->add_option("--bits", a.bits, "Bits per channel of display-encoded outputs: 8 (default) or 16 (PNG, PPM, SGI, DPX, IFF, RLA)");
}

void add_camera_options(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--look-from", a.look_from, "Camera position X,Y,Z (world space)")->delimiter(',')->expected(3);
  cmd->add_option("--look-at", a.look_at, "Point the camera looks at, X,Y,Z")->delimiter(',')->expected(3);
  cmd->add_option("--up", a.up, "Camera up direction X,Y,Z")->delimiter(',')->expected(3);
  cmd->add_option("--fov", a.fov, "Vertical field of view in degrees (perspective cameras)");
  cmd->add_option("--aperture", a.aperture, "Thin-lens aperture radius in scene units (0 = pinhole)")
      ->check(non_negative);
  cmd->add_option("--focus-distance", a.focus_distance, "Focus distance along the view axis")->check(CLI::PositiveNumber);
  cmd->add_option("--env", a.env,
                  "Environment light: an equirectangular image (EXR, HDR, any format OpenImageIO reads) or a radiance R,G,B");
  cmd->add_option("--env-scale", a.env_scale, "Multiplies the environment's radiance")->check(non_negative);
  cmd->add_option("--env-rotate", a.env_rotate, "Rotates the environment about +y, in degrees");
  cmd->add_option("--shutter", a.shutter, "Shutter interval OPEN,CLOSE in seconds (motion blur)")->delimiter(',');
  cmd->add_option("--camera", a.camera, "glTF: camera name or index (default: the first camera in the scene)");
  cmd->add_option("--scene", a.gltf_scene, "glTF: the scene index to render (default: the file's default scene)")
      ->check(non_negative);
}

void add_integrator_options(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--max-depth", a.max_depth, "Maximum reflection and refraction bounces, delta or glossy (default 8)")->check(CLI::Range(0, 100000));
  cmd->add_option("--split-depth", a.split_depth,
                  "Glass hits below this depth trace both reflection and refraction, deeper ones one of them chosen by weight (default: the scene's)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--seed", a.seed, "Random seed");
  cmd->add_option("--ray-epsilon", a.ray_epsilon,
                  "Fixed ray-origin offset in scene units (default 0: offsets from floating-point error bounds)")
      ->check(non_negative);
  cmd->add_option("--sampler", a.sampler, "Sampler: regular, stratified, independent, sobol (default) or zsobol")
      ->check(CLI::IsMember({"regular", "stratified", "independent", "sobol", "zsobol"}));
  cmd->add_option("--filter", a.filter, "Pixel filter: box (default), tent, gaussian or mitchell")
      ->check(CLI::IsMember({"box", "tent", "gaussian", "mitchell"}));
  cmd->add_option("--filter-radius", a.filter_radius, "Filter radius in pixels (default: 0.5, 1, 1.5, 2 by filter)")
      ->check(CLI::Range(0.5f, 8.0f));
  cmd->add_option("--light-samples", a.light_samples, "Shadow rays per area light per shading point (default 1)")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--light-sampling", a.light_sampling, "Area-light sampling: auto (default: solid angle where the light's distance varies over it, else area), area or solid-angle");
  cmd->add_option("--glossy-samples", a.glossy_samples, "Lobe rays at the first glossy hit of a path (default 4)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("--no-terminator-fix", a.no_terminator_fix,
                "Shadow rays leave from the flat triangle, not from Hanika's lifted point (for comparison)");
  cmd->add_flag("--robust", a.robust, "Embree's robust (watertight) traversal, at a cost; see docs/stability.md");
  cmd->add_option("--integrator", a.integrator,
                  "whitted (default: one path at a time, depth first) or wavefront (batches of samples, rays "
                  "traced in 16-ray packets stage by stage; the same image; docs/wavefront.md)")
      ->check(CLI::IsMember({"whitted", "wavefront"}));
  cmd->add_flag("--no-packets", a.no_packets, "Trace camera rays one by one instead of in 16-ray packets (same image; for measuring)");
  cmd->add_flag("--no-glossy-mis", a.no_glossy_mis,
                "Glossy lobes see area lights by lobe sampling only (no MIS with light sampling): for checking MIS");
  cmd->add_option("--set", a.sets, "Override a native scene value before it is read, KEY.PATH=VALUE "
                  "(render.max_depth=4, materials.glass.ior=1.33, shapes[0].radius=2); repeatable");
  cmd->add_flag("--no-default-lights", a.no_default_lights,
                "glTF: do not light files without KHR_lights_punctual lights by the built-in studio environment");
  cmd->add_option("--lumens-per-watt", a.gltf.lumens_per_watt,
                  "glTF: divides KHR_lights_punctual candela and lux into W/sr and W/m^2 (default 683, what Blender "
                  "exports; 1 reads the file's numbers as W/sr, as glTF viewers and Blender's Unitless mode do)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--ignore-required-extensions", a.gltf.ignore_required_extensions,
                "glTF: render files whose extensionsRequired lists unsupported extensions (with a warning each)");
}

void add_run_options(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--threads", a.threads, "Worker threads (0 = all cores)")->check(CLI::Range(0, 1024));
  cmd->add_option("--tile-size", a.tile_size, "Tile side in pixels (the image does not depend on it)")->check(CLI::Range(1, 4096));
  cmd->add_option("--frame", a.frame, "Render frame F at time F / fps (scene motion, glTF animations)");
  cmd->add_option("--frames", a.frames, "Render frames A-B in one process (output names need %04d)");
  cmd->add_option("--fps", a.fps, "Frames per second for --frame/--frames (default 24)")->check(CLI::PositiveNumber);
  cmd->add_option("--time", a.time, "Render the scene at this time in seconds");
  cmd->add_option("--checkpoint", a.checkpoint, "Write the partial image (atomically) every this many seconds")
      ->check(non_negative);
  cmd->add_flag("--resume", a.resume,
                "Go on from the EXR output: a partial render, or a finished one to a higher --spp (see docs/robustness.md)");
  cmd->add_option("--grace", a.grace, "Seconds a SIGINT/SIGTERM waits for the current pass (default 2)")
      ->check(non_negative);
  cmd->add_option("--progress", a.progress, "Progress report: bar (on a terminal), json (lines on stderr) or none")
      ->check(CLI::IsMember({"bar", "json", "none"}));
  cmd->add_flag_callback("-q,--quiet", [&a] { a.verbosity = Verbosity::Quiet; }, "Print errors only (the exit code tells a stop)");
  cmd->add_flag_callback("-v,--verbose", [&a] { a.verbosity = Verbosity::Verbose; },
                         "Also print the scene, camera, resume decisions and passes");
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene (the built-in Cornell box when SCENE is omitted)");
  cmd->add_option("scene", args->scene, "Scene file (.json, .gltf, .glb)");
  add_image_options(cmd, *args);
  add_camera_options(cmd, *args);
  add_integrator_options(cmd, *args);
  add_run_options(cmd, *args);
  cmd->add_option("--compare", args->compare_reference,
                  "Compare the render against this reference image and exit 0/1 by the thresholds below");
  add_compare_options(cmd, args->compare, true);
  return [args] {
    if (args->outputs.empty() && args->compare_reference.empty()) args->outputs.push_back("render.png");
    return run_render(*args);
  };
}

}  // namespace lancer::app
