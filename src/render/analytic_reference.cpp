// Analytic references: Lambert's polygon irradiance and point lights on one diffuse plane, from
// the scene's description (world space), so a light the renderer dropped still shows.
#include "lancer/render/analytic_reference.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace lancer {
namespace {

/// A one-sided quad light as described: world-space corners in polygon order, front normal.
struct QuadLight {
  DVec3 p[4];
  DVec3 front{0.0};
  DVec3 radiance{0.0};
};

}  // namespace

double polygon_irradiance(const DVec3* vertices, int count, const DVec3& x, const DVec3& n, double radiance) {
  // E = L/2 sum_i beta_i (n . g_i): beta_i the angle edge i subtends, g_i its plane's unit normal
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    const DVec3 a = glm::normalize(vertices[i] - x), b = glm::normalize(vertices[(i + 1) % count] - x);
    const double beta = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
    const DVec3 c = glm::cross(a, b);
    const double len = glm::length(c);
    if (len > 0.0) sum += beta * glm::dot(n, c / len);
  }
  return 0.5 * radiance * std::abs(sum);
}

std::optional<Image> analytic_reference(const Scene& scene, std::string& why_not, int subsamples) {
  const RenderSettings& rs = scene.render;
  if (scene.camera_rays().has_aperture()) return why_not = "the camera has an aperture", std::nullopt;
  if (scene.has_motion()) return why_not = "the scene moves", std::nullopt;
  if (rs.filter != "box" || (rs.filter_radius != 0.0f && rs.filter_radius != 0.5f)) return why_not = "the filter is not a pixel box", std::nullopt;
  int receivers = 0;
  for (const Shape& s : scene.shapes) {
    const Material& m = scene.materials[s.material];
    if (m.emits()) continue;
    ++receivers;
    if (m.kind != MaterialKind::Diffuse || m.albedo_texture >= 0 || m.normal_texture >= 0 || max_component(m.specular) > 0.0f ||
        max_component(m.ambient) > 0.0f) {
      return why_not = "material \"" + m.name + "\" is not a plain diffuse one", std::nullopt;
    }
    if (s.kind != GeometryKind::Mesh || scene.meshes[s.geometry].indices.size() != 6) {
      return why_not = "shape \"" + s.name + "\" is not a quad", std::nullopt;
    }
  }
  if (receivers != 1) return why_not = "the scene has " + std::to_string(receivers) + " non-emitting shapes (one plane only)", std::nullopt;
  // the lights as the scene describes them (world space), not as the renderer classified them
  std::vector<QuadLight> quads;
  for (const Shape& s : scene.shapes) {
    const Material& m = scene.materials[s.material];
    if (!m.emits()) continue;
    if (s.kind != GeometryKind::Mesh || !s.motion.empty() || m.back_face == BackFace::Shade || m.emission_texture >= 0) {
      return why_not = "an area light is not a plain one-sided quad", std::nullopt;
    }
    const TriangleMesh& mesh = scene.meshes[s.geometry];
    if (mesh.positions.size() != 4 || mesh.indices != std::vector<uint32_t>{0, 1, 2, 0, 2, 3}) {
      return why_not = "an area light is not a plain one-sided quad", std::nullopt;
    }
    QuadLight q;
    const DMat4 w = s.world_at(scene.render.shutter_open);
    for (int i = 0; i < 4; ++i) q.p[i] = DVec3(w * glm::dvec4(DVec3(mesh.positions[size_t(i)]), 1.0));
    q.front = glm::cross(q.p[1] - q.p[0], q.p[3] - q.p[0]) * (glm::determinant(glm::dmat3(w)) < 0.0 ? -1.0 : 1.0);
    q.radiance = DVec3(m.emission);
    quads.push_back(q);
  }
  for (const Light& l : scene.lights) {
    if (l.kind != LightKind::Point || l.range > 0.0f) return why_not = "a delta light is not an unlimited point light", std::nullopt;
  }

  const CameraRays& camera = scene.camera_rays();
  Image img;
  img.width = rs.width;
  img.height = rs.height;
  img.channels = {"R", "G", "B"};
  img.pixels.assign(size_t(rs.width) * size_t(rs.height) * 3, 0.0f);
  std::atomic<bool> ok{true};
  tbb::parallel_for(0, rs.height, [&](int y) {
    for (int x = 0; x < rs.width; ++x) {
      DVec3 sum(0.0);
      for (int sy = 0; sy < subsamples; ++sy) {
        for (int sx = 0; sx < subsamples; ++sx) {
          const Ray ray = camera.generate(float(x) + (float(sx) + 0.5f) / float(subsamples), float(y) + (float(sy) + 0.5f) / float(subsamples));
          SurfaceInteraction si;
          if (!scene.intersect(ray, si)) {
            sum += DVec3(rs.background);
            continue;
          }
          const Material& m = scene.materials[si.material];
          const DVec3 wo = -glm::normalize(DVec3(ray.d));
          DVec3 n(si.ng);
          if (m.emits()) {
            if (glm::dot(n, wo) > 0.0) sum += DVec3(m.emission);
            continue;
          }
          if (glm::dot(n, wo) < 0.0) {
            if (m.back_face != BackFace::Shade) continue;
            n = -n;
          }
          const DVec3 p = DVec3(si.p) + scene.render_origin();  // world space
          DVec3 e(0.0);
          for (const QuadLight& q : quads) {
            for (const DVec3& v : q.p) {
              if (glm::dot(v - p, n) <= 0.0) ok = false;  // the light crosses the horizon
            }
            if (glm::dot(p - q.p[0], q.front) <= 0.0) continue;  // behind the light
            for (int k = 0; k < 3; ++k) e[k] += polygon_irradiance(q.p, 4, p, n, q.radiance[k]);
          }
          for (const Light& l : scene.lights) {
            const DVec3 d = l.position - p;
            const double dist2 = glm::dot(d, d), cos_theta = glm::dot(n, d) / std::sqrt(dist2);
            if (cos_theta > 0.0) e += DVec3(l.intensity) * (cos_theta / dist2);
          }
          sum += DVec3(m.albedo) * e / M_PI;
        }
      }
      const DVec3 mean = sum / double(subsamples * subsamples);
      float* px = &img.pixels[(size_t(y) * size_t(rs.width) + size_t(x)) * 3];
      for (int k = 0; k < 3; ++k) px[k] = float(mean[k]);
    }
  });
  if (!ok) return why_not = "an area light crosses the receiver's horizon", std::nullopt;
  return img;
}

}  // namespace lancer
