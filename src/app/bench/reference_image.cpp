// Bench references: analytic, given, or cached high-spp renders (keyed by scene bytes + settings).
#include "app/bench/reference_image.h"

#include "lancer/core/error.h"
#include "lancer/core/hash.h"
#include "lancer/core/version.h"
#include "lancer/io/image_reader.h"
#include "lancer/io/image_writer.h"
#include "lancer/render/analytic_reference.h"
#include "lancer/render/renderer.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace lancer::app {
namespace fs = std::filesystem;
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Mean over pixels and channels of the variance of the mean / (value^2 + 0.01): the relMSE the
/// reference's own noise adds to every measured relMSE.
double noise_relmse(const Film& film) {
  double sum = 0.0;
  for (int y = 0; y < film.height(); ++y) {
    for (int x = 0; x < film.width(); ++x) {
      const Rgb v = film.variance_of_mean(x, y), p = film.pixel(x, y);
      for (int k = 0; k < 3; ++k) sum += double(v[k]) / (double(p[k]) * double(p[k]) + 0.01);
    }
  }
  return sum / (3.0 * double(film.width()) * double(film.height()));
}

}  // namespace

static std::string default_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/lancer/references";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/lancer/references";
  return ".lancer-cache/references";
}

void write_text_atomic(const std::string& path, const std::string& text) {
  const fs::path target(path);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw UsageError(fmt::format("cannot write {}", path));
    out << text;
    if (!out.flush()) throw UsageError(fmt::format("cannot write {}", path));
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw UsageError(fmt::format("cannot write {}", path));
  }
}

BenchReference bench_reference(Scene& scene, const ReferenceRequest& req) {
  const RenderSettings& rs = scene.render;
  BenchReference ref;
  if (!req.given.empty() && req.given != "analytic") {
    ref.image = read_image(req.given);
    if (ref.image.width != rs.width || ref.image.height != rs.height) {
      throw UsageError(fmt::format("--reference {} is {}x{}, the bench renders {}x{}", req.given, ref.image.width,
                                   ref.image.height, rs.width, rs.height));
    }
    ref.description = fmt::format("`{}`", req.given);
    ref.path = req.given;
    return ref;
  }
  std::string why_not;
  if (auto exact = analytic_reference(scene, why_not)) {
    ref.image = std::move(*exact);
    ref.path = "analytic";
    ref.description = "analytic (Lambert's polygon irradiance and I cos θ / d² on the diffuse plane, 8×8 points per pixel)";
    return ref;
  }
  if (req.given == "analytic") throw UsageError(fmt::format("--reference analytic: {} has no analytic image ({})", scene.source, why_not));

  // a high-sample render, cached under a key of the scene's bytes and the settings that matter
  const std::string key_text = fmt::format("{}|{}x{}|depth {}|spp {}|{}|{}|lancer {}", read_all(req.scene_path), rs.width,
                                           rs.height, rs.max_depth, req.spp, rs.light_samples, rs.glossy_samples, version_string());
  const std::string stem = fs::path(req.scene_path).stem().string();
  const std::string dir = req.cache_dir.empty() ? default_cache_dir() : req.cache_dir;
  const std::string path = fmt::format("{}/{}-{:016x}.exr", dir, stem, fnv1a_64(key_text));
  ref.description = fmt::format("{} spp stratified render, cached as `{}`", req.spp, fs::path(path).filename().string());
  ref.path = path;
  if (!req.refresh && fs::exists(path)) {
    ref.image = read_image(path);
    const auto it = ref.image.metadata.find("lancer:noise_relmse");
    if (it != ref.image.metadata.end()) ref.noise_relmse = std::atof(it->second.c_str());
    return ref;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError(fmt::format("cannot create the reference cache folder {}: {}", dir, ec.message()));
  std::fprintf(stderr, "rendering the reference of %s at %d spp (cached in %s)\n", scene.source.c_str(), req.spp, path.c_str());
  RenderSettings saved = scene.render;
  scene.render.spp = req.spp;
  scene.render.sampler = "stratified";
  scene.render.split_depth = split_at_every_depth;  // both glass rays at every depth: the reference does not share a lobe choice's noise
  RenderOptions options = render_options_for(scene.render);
  options.threads = req.threads;
  options.track_variance = true;
  const RenderOutput out = render_image(scene, options);
  scene.render = saved;
  ref.noise_relmse = noise_relmse(out.film);
  Image rgb = out.film.to_image();
  Image only_rgb;
  only_rgb.width = rgb.width, only_rgb.height = rgb.height, only_rgb.channels = {"R", "G", "B"};
  only_rgb.pixels.reserve(size_t(rgb.width) * size_t(rgb.height) * 3);
  for (int y = 0; y < rgb.height; ++y)
    for (int x = 0; x < rgb.width; ++x)
      for (int k = 0; k < 3; ++k) only_rgb.pixels.push_back(rgb.at(x, y, k));
  write_image(path, only_rgb,
              {{"lancer:scene", scene.source}, {"lancer:spp", req.spp}, {"lancer:noise_relmse", fmt::format("{:.6g}", ref.noise_relmse)},
               {"lancer:render_time", float(out.seconds)}},
              0.0f);
  ref.image = std::move(only_rgb);
  return ref;
}

}  // namespace lancer::app
