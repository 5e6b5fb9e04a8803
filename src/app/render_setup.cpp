// Command-line overrides of the scene's camera and render settings.
#include "app/render_setup.h"

#include "app/cli_checks.h"
#include "lancer/core/error.h"
#include "lancer/core/hash.h"
#include "lancer/io/environment_loader.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace lancer::app {
namespace {

DVec3 vec3(const std::vector<double>& v) { return DVec3(v[0], v[1], v[2]); }

/// --width or --height alone keeps the scene's aspect ratio; --scale multiplies both.
void apply_size(RenderSettings& rs, const RenderArgs& a) {
  const double aspect = double(rs.width) / double(rs.height);
  if (a.width && a.height) {
    rs.width = *a.width, rs.height = *a.height;
  } else if (a.width) {
    rs.width = *a.width;
    rs.height = std::max(1, int(std::lround(*a.width / aspect)));
  } else if (a.height) {
    rs.height = *a.height;
    rs.width = std::max(1, int(std::lround(*a.height * aspect)));
  }
  if (a.scale) {
    rs.width = std::max(1, int(std::lround(rs.width * *a.scale)));
    rs.height = std::max(1, int(std::lround(rs.height * *a.scale)));
  }
  if (rs.width > 32768 || rs.height > 32768) {
    throw UsageError(fmt::format("the image would be {}x{}: at most 32768 pixels a side (--width, --height, --scale)",
                                 rs.width, rs.height));
  }
}

void apply_camera(Camera& cam, const RenderArgs& a) {
  const bool moved = !a.look_from.empty() || !a.look_at.empty() || !a.up.empty();
  if (!a.look_from.empty()) check_triple(a.look_from, "--look-from"), cam.position = vec3(a.look_from);
  if (!a.look_at.empty()) check_triple(a.look_at, "--look-at"), cam.look_at = vec3(a.look_at);
  if (!a.up.empty()) check_triple(a.up, "--up"), cam.up = vec3(a.up);
  if (moved) {
    cam.motion.clear();  // a pose given on the command line holds for the whole shutter
    const DVec3 forward = cam.look_at - cam.position;
    if (glm::length(forward) == 0.0) throw UsageError("--look-from and --look-at: the camera looks at its own position");
    if (glm::length(glm::cross(forward, cam.up)) == 0.0) throw UsageError("--up is parallel to the viewing direction");
  }
  if (a.fov) {
    if (cam.projection != Projection::Perspective) throw UsageError("--fov: the scene's camera is orthographic");
    if (!(*a.fov > 0.0 && *a.fov < 180.0)) throw UsageError(fmt::format("--fov {}: expected degrees in (0, 180)", *a.fov));
    cam.fov_y_degrees = float(*a.fov);
  }
  if (a.aperture) cam.aperture_radius = *a.aperture;
  if (a.focus_distance) cam.focus_distance = *a.focus_distance;
}

}  // namespace

GltfOptions gltf_options_for(const RenderArgs& a, const std::vector<double>& shutter, std::optional<double> frame_time) {
  GltfOptions gltf = a.gltf;
  gltf.default_lights = !a.no_default_lights;
  if (a.camera) gltf.camera = *a.camera;
  if (a.gltf_scene) gltf.scene = *a.gltf_scene;
  if (shutter.size() == 2) {
    gltf.shutter_open = shutter[0];
    gltf.shutter_close = shutter[1];
  } else if (frame_time) {
    gltf.shutter_open = gltf.shutter_close = *frame_time;  // glTF animations at the frame's time
  }
  return gltf;
}

void check_native_scene_choices(const RenderArgs& a, const std::string& scene_file) {
  const std::string name = scene_file.empty() ? "the built-in scene" : scene_file;
  if (a.camera && *a.camera != "0") {
    throw UsageError(fmt::format("--camera {}: {} is a native scene with one camera (index 0); --camera chooses "
                                 "among a glTF file's cameras",
                                 *a.camera, name));
  }
  if (a.gltf_scene && *a.gltf_scene != 0) {
    throw UsageError(fmt::format("--scene {}: {} is a native scene (one scene, index 0); --scene chooses among a "
                                 "glTF file's scenes",
                                 *a.gltf_scene, name));
  }
}

void apply_render_overrides(Scene& scene, const RenderArgs& a, const std::vector<double>& shutter,
                            std::optional<double> frame_time) {
  RenderSettings& rs = scene.render;
  apply_size(rs, a);
  if (a.spp) rs.spp = *a.spp;
  if (a.max_depth) rs.max_depth = *a.max_depth;
  if (a.split_depth) rs.split_depth = *a.split_depth;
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
  apply_camera(scene.camera, a);
  if (a.sampler) rs.sampler = *a.sampler;
  if (a.filter) rs.filter = *a.filter;
  if (a.filter_radius) rs.filter_radius = *a.filter_radius;
  if (a.light_samples) rs.light_samples = *a.light_samples;
  if (a.glossy_samples) rs.glossy_samples = *a.glossy_samples;
  if (a.light_sampling && !parse_light_sampling(*a.light_sampling, rs.light_sampling)) {
    throw UsageError(fmt::format("--light-sampling: unknown strategy \"{}\" (expected area, solid-angle or auto)", *a.light_sampling));
  }
}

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

std::string environment_text(const Environment& e) {
  if (!e.enabled) return "none";
  std::string s = fmt::format("radiance {},{},{} scale {} rotate {}", e.radiance.r, e.radiance.g, e.radiance.b, e.scale,
                              e.rotate_y_degrees);
  if (!e.texels.empty()) {
    s += fmt::format(" image {} {}x{} texels {:016x}", e.source, e.width, e.height,
                     fnv1a_64(std::string_view(reinterpret_cast<const char*>(e.texels.data()), e.texels.size() * sizeof(Rgb))));
  }
  return s;
}

std::string camera_text(const Camera& c) {
  std::string s = fmt::format("{} {},{},{} -> {},{},{} up {},{},{} fov {} half {} aperture {} focus {} blades {}",
                              c.projection == Projection::Perspective ? "perspective" : "orthographic", c.position.x,
                              c.position.y, c.position.z, c.look_at.x, c.look_at.y, c.look_at.z, c.up.x, c.up.y, c.up.z,
                              c.fov_y_degrees, c.half_height, c.aperture_radius, c.focus_distance, c.blades);
  std::string motion;
  for (const CameraKey& k : c.motion) {
    motion += fmt::format("{} {},{},{} {},{},{} {},{},{};", k.time, k.position.x, k.position.y, k.position.z, k.look_at.x,
                          k.look_at.y, k.look_at.z, k.up.x, k.up.y, k.up.z);
  }
  if (!motion.empty()) s += fmt::format(" motion {} poses {:016x}", c.motion.size(), fnv1a_64(motion));
  return s;
}

}  // namespace lancer::app
