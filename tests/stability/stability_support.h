// Helpers for the stability suite: scene transforms, image differences, small scene builders.
#pragma once

#include "lancer/render/renderer.h"
#include "lancer/scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

namespace lancer::stability {

/// Applies world_from_world to every shape, light and camera; light intensity scales by
/// intensity_scale (s^2 for a uniform scale s keeps irradiance unchanged).
inline void transform_scene(Scene& s, const DMat4& m, double intensity_scale) {
  for (Shape& sh : s.shapes) sh.world_from_object = m * sh.world_from_object;
  for (Light& l : s.lights) {
    l.position = DVec3(m * glm::dvec4(l.position, 1.0));
    if (l.kind != LightKind::Directional) l.intensity *= float(intensity_scale);
  }
  s.camera.position = DVec3(m * glm::dvec4(s.camera.position, 1.0));
  s.camera.look_at = DVec3(m * glm::dvec4(s.camera.look_at, 1.0));
}

inline std::vector<float> render(Scene& s, float fixed_epsilon = 0.0f, bool robust = false) {
  AccelOptions a;
  a.robust = robust;
  s.commit(a);
  RenderOptions o = render_options_for(s.render);
  o.integrator.offset.fixed_epsilon = fixed_epsilon;
  return render_image(s, o).film.rgb();
}

/// Pixels whose value differs from the reference by more than 1e-3 relative + 1e-4.
inline int differing_pixels(const std::vector<float>& a, const std::vector<float>& ref) {
  int n = 0;
  for (size_t p = 0; p + 2 < ref.size(); p += 3) {
    bool differ = false;
    for (size_t c = 0; c < 3; ++c) {
      const float x = a[p + c], y = ref[p + c];
      differ |= !(std::abs(x - y) <= 1e-3f * std::abs(y) + 1e-4f);
    }
    n += differ;
  }
  return n;
}

inline Material diffuse(float albedo) {
  Material m;
  m.albedo = Rgb(albedo);
  return m;
}

inline Material emitter(float radiance) {
  Material m;
  m.albedo = Rgb(0.0f);
  m.emission = Rgb(radiance);
  return m;
}

inline Material glass(float ior, int priority = 0) {
  Material m;
  m.kind = MaterialKind::Dielectric;
  m.ior = ior;
  m.priority = priority;
  return m;
}

inline uint32_t add_material(Scene& s, const Material& m) {
  s.materials.push_back(m);
  return uint32_t(s.materials.size() - 1);
}

inline void add_mesh(Scene& s, TriangleMesh mesh, uint32_t material, const DMat4& m = DMat4(1.0)) {
  s.meshes.push_back(std::move(mesh));
  Shape sh;
  sh.geometry = uint32_t(s.meshes.size() - 1);
  sh.material = material;
  sh.world_from_object = m;
  s.shapes.push_back(sh);
}

/// Centroid in x (pixels) of the middle row's brightness.
inline double row_centroid(const std::vector<float>& rgb, int width, int height) {
  const int y = height / 2;
  double sum = 0.0, sx = 0.0;
  for (int x = 0; x < width; ++x) {
    const double v = rgb[(size_t(y) * width + x) * 3 + 1];
    sum += v;
    sx += v * (x + 0.5);
  }
  return sum > 0.0 ? sx / sum : -1.0;
}

/// The green channel summed over the whole image.
inline double image_sum(const std::vector<float>& rgb) {
  double sum = 0.0;
  for (size_t i = 1; i < rgb.size(); i += 3) sum += rgb[i];
  return sum;
}

inline double row_sum(const std::vector<float>& rgb, int width, int height) {
  const int y = height / 2;
  double sum = 0.0;
  for (int x = 0; x < width; ++x) sum += rgb[(size_t(y) * width + x) * 3 + 1];
  return sum;
}

}  // namespace lancer::stability
