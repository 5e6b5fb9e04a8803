// glTF image-test helpers.
#include "support/gltf_render.h"

#include "lancer/core/image.h"
#include "lancer/core/log.h"
#include "lancer/io/image_writer.h"
#include "lancer/render/renderer.h"
#include "support/test_scenes.h"

#include <algorithm>
#include <cmath>

namespace lancer::test {

Scene load_fixture(const GltfFixture& f, const std::string& dir, const std::string& name, GltfOptions options) {
  const std::string path = dir + "/" + name + ".gltf";
  write_file(path, f.text());
  set_warnings_enabled(false);
  Scene s = load_gltf(path, options);
  set_warnings_enabled(true);
  return s;
}

void write_texture(const std::string& path, int w, int h, const std::function<Vec4(int, int)>& texel) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = {"R", "G", "B", "A"};
  img.pixels.resize(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Vec4 t = texel(x, y);
      for (int c = 0; c < 4; ++c) img.at(x, y, c) = t[c];
    }
  write_image(path, img, {}, 0.0f);
}

void view_quad_from_front(GltfFixture& f, double irradiance) {
  f.j["cameras"].push_back({{"type", "perspective"}, {"perspective", {{"yfov", 2.0 * std::atan(1.0 / 3.0)}, {"aspectRatio", 1.0}, {"znear", 0.1}}}});
  f.root({{"camera", int(f.j["cameras"].size()) - 1}, {"translation", {0, 0, 3}}});
  f.j["extensions"]["KHR_lights_punctual"]["lights"].push_back({{"type", "directional"}, {"intensity", 683.0 * irradiance}});
  const int light = int(f.j["extensions"]["KHR_lights_punctual"]["lights"].size()) - 1;
  // the node's -z turned 45 degrees about (1, 1, 0)
  const double h = std::sin(M_PI / 8.0) / std::sqrt(2.0);
  f.root({{"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}, {"rotation", {h, h, 0.0, std::cos(M_PI / 8.0)}}});
}

std::vector<float> render_rgb(Scene& scene, int size, int spp) {
  scene.render.width = scene.render.height = size;
  scene.render.spp = spp;
  scene.commit();
  return render_image(scene, render_options_for(scene.render)).film.rgb();
}

ImageDiff image_diff(const std::vector<float>& a, const std::vector<float>& b) {
  ImageDiff d;
  if (a.size() != b.size() || a.empty()) return {1e30, 1e30};
  for (size_t i = 0; i < a.size(); ++i) {
    const double e = std::abs(double(a[i]) - double(b[i]));
    d.max = std::max(d.max, std::isfinite(e) ? e : 1e30);
    d.mean += e;
  }
  d.mean /= double(a.size());
  return d;
}

double value_range(const std::vector<float>& a) {
  if (a.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
  return double(*hi) - double(*lo);
}

Vec3 pixel(const std::vector<float>& rgb, int size, int x, int y) {
  const size_t i = (size_t(y) * size_t(size) + size_t(x)) * 3;
  return Vec3(rgb[i], rgb[i + 1], rgb[i + 2]);
}

}  // namespace lancer::test
