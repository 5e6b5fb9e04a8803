// Area-light sampling: area or solid-angle sampling, converted to a solid-angle pdf at x.
#include "lancer/scene/emitter.h"

#include "lancer/core/float_bits.h"
#include "lancer/scene/spherical_sampling.h"

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

// below this solid angle (sr) the spherical parametrisations lose precision; area sampling is
// then as good (pbrt-v4 uses the same kind of cut-off)
constexpr float min_spherical_solid_angle = 3e-4f;

/// Fills direction, distance and the solid-angle pdf from an area pdf; false when the light
/// faces away from x (one-sided) or x is on it.
bool finish(EmitterSample& s, const Vec3& x, float pdf_area, bool two_sided) {
  const Vec3 d = s.p - x;
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0f)) return false;
  s.distance = std::sqrt(dist2);
  s.wi = d / s.distance;
  float cos_l = -glm::dot(s.n, s.wi);
  if (cos_l < 0.0f) {
    if (!two_sided) return false;
    cos_l = -cos_l;
    s.n = -s.n;
  }
  if (!(cos_l > 0.0f)) return false;
  if (pdf_area > 0.0f) s.pdf = pdf_area * dist2 / cos_l;
  return s.pdf > 0.0f && std::isfinite(s.pdf);
}

Vec3 uniform_sphere(const Vec2& u) {
  const float z = 1.0f - 2.0f * u.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.0f * pi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

Rgb radiance_at(const Emitter& e, const std::vector<Texture>& textures, const Vec2& uv) {
  return e.texture >= 0 ? e.radiance * Rgb(eval_texture(textures[size_t(e.texture)], uv)) : e.radiance;
}

bool sample_triangle(const Emitter& e, const EmitterTriangle& t, float pick_pdf, const std::vector<Texture>& textures,
                     const Vec3& x, const Vec2& u, LightSampling strategy, EmitterSample& s) {
  const Vec3 n = glm::normalize(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
  const bool facing = glm::dot(x - t.p0, n) > 0.0f;
  if (!facing && !e.two_sided) return false;
  float b1, b2;
  float solid_angle = 0.0f;
  if (strategy == LightSampling::SolidAngle) solid_angle = spherical_triangle_solid_angle(t.p0, t.p1, t.p2, x);
  if (solid_angle > min_spherical_solid_angle) {
    // the direction, then where it meets the triangle's plane, as barycentrics
    const Vec3 w = sample_spherical_triangle(t.p0, t.p1, t.p2, x, u.x, u.y);
    const Vec3 e1 = t.p1 - t.p0, e2 = t.p2 - t.p0, s0 = x - t.p0;
    const Vec3 pv = glm::cross(w, e2);
    const float det = glm::dot(e1, pv);
    if (det == 0.0f) return false;
    b1 = std::clamp(glm::dot(s0, pv) / det, 0.0f, 1.0f);
    const Vec3 qv = glm::cross(s0, e1);
    b2 = std::clamp(glm::dot(w, qv) / det, 0.0f, 1.0f - b1);
  } else {
    const float su = std::sqrt(u.x);
    b1 = 1.0f - su;
    b2 = u.y * su;
    solid_angle = 0.0f;
  }
  const float b0 = 1.0f - b1 - b2;
  s.p = b0 * t.p0 + b1 * t.p1 + b2 * t.p2;
  s.p_error = gamma_bound(7) * (glm::abs(b0 * t.p0) + glm::abs(b1 * t.p1) + glm::abs(b2 * t.p2));
  s.n = n;
  s.radiance = radiance_at(e, textures, b0 * t.uv0 + b1 * t.uv1 + b2 * t.uv2);
  if (solid_angle > 0.0f) {
    s.pdf = pick_pdf / solid_angle;
    return finish(s, x, 0.0f, e.two_sided);
  }
  return finish(s, x, pick_pdf / t.area, e.two_sided);
}

}  // namespace

float emitter_pdf(const Emitter& e, const Vec3& x, const Vec3& y, const Vec3& n_y, uint32_t primitive, LightSampling strategy) {
  const Vec3 d = y - x;
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0f)) return 0.0f;
  float cos_l = -glm::dot(n_y, d) / std::sqrt(dist2);
  if (cos_l <= 0.0f) {
    if (!e.two_sided) return 0.0f;
    cos_l = -cos_l;
  }
  if (!(cos_l > 0.0f)) return 0.0f;
  const float area_to_solid = dist2 / cos_l;
  switch (e.kind) {
    case EmitterKind::Rectangle:
      if (strategy == LightSampling::SolidAngle) {
        const SphericalRectangle sr(e.corner, e.edge_u, e.edge_v, x);
        if (sr.solid_angle > min_spherical_solid_angle) return 1.0f / sr.solid_angle;
      }
      return area_to_solid / e.area;
    case EmitterKind::Disk: return area_to_solid / e.area;
    case EmitterKind::Sphere: {
      const float omc = strategy == LightSampling::SolidAngle ? sphere_cone_one_minus_cos(e.center, e.radius, x) : 0.0f;
      return omc > 0.0f ? 1.0f / (2.0f * pi * omc) : area_to_solid / e.area;
    }
    case EmitterKind::Triangles: {
      if (primitive >= e.triangles.size()) return 0.0f;
      const EmitterTriangle& t = e.triangles[primitive];
      if (!(t.area > 0.0f)) return 0.0f;
      const float pick = t.area / e.area;
      if (strategy == LightSampling::SolidAngle) {
        const float omega = spherical_triangle_solid_angle(t.p0, t.p1, t.p2, x);
        if (omega > min_spherical_solid_angle) return pick / omega;
      }
      return pick / t.area * area_to_solid;
    }
  }
  return 0.0f;
}

bool parse_light_sampling(const std::string& name, LightSampling& s) {
  if (name == "area") s = LightSampling::Area;
  else if (name == "solid-angle") s = LightSampling::SolidAngle;
  else return false;
  return true;
}

const char* light_sampling_name(LightSampling s) { return s == LightSampling::Area ? "area" : "solid-angle"; }

void prepare_emitter(Emitter& e) {
  switch (e.kind) {
    case EmitterKind::Rectangle:
      e.area = glm::length(glm::cross(e.edge_u, e.edge_v));
      e.normal = glm::normalize(glm::cross(e.edge_u, e.edge_v));
      break;
    case EmitterKind::Disk:
      e.area = pi * e.radius * e.radius;
      orthonormal_basis(e.normal, e.tangent, e.bitangent);
      break;
    case EmitterKind::Sphere: e.area = 4.0f * pi * e.radius * e.radius; break;
    case EmitterKind::Triangles: {
      e.area = 0.0f;
      e.triangle_cdf.clear();
      for (EmitterTriangle& t : e.triangles) {
        t.area = 0.5f * glm::length(glm::cross(t.p1 - t.p0, t.p2 - t.p0));
        e.area += t.area;
        e.triangle_cdf.push_back(e.area);
      }
      for (float& c : e.triangle_cdf) c /= e.area;
      break;
    }
  }
  e.power = luminance(e.radiance) * e.area * pi * (e.two_sided ? 2.0f : 1.0f);
}

bool sample_emitter(const Emitter& e, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u, float u_pick,
                    LightSampling strategy, EmitterSample& s) {
  s = EmitterSample{};
  switch (e.kind) {
    case EmitterKind::Rectangle: {
      const bool facing = glm::dot(x - e.corner, e.normal) > 0.0f;
      if (!facing && !e.two_sided) return false;
      Vec2 ab = u;
      float pdf_area = 1.0f / e.area;
      if (strategy == LightSampling::SolidAngle) {
        const SphericalRectangle sr(e.corner, e.edge_u, e.edge_v, x);
        if (sr.solid_angle > min_spherical_solid_angle) {
          ab = sr.sample(u.x, u.y);
          s.pdf = 1.0f / sr.solid_angle;
          pdf_area = 0.0f;
        }
      }
      s.p = e.corner + ab.x * e.edge_u + ab.y * e.edge_v;
      s.p_error = gamma_bound(5) * (glm::abs(e.corner) + glm::abs(ab.x * e.edge_u) + glm::abs(ab.y * e.edge_v));
      s.n = e.normal;
      s.radiance = radiance_at(e, textures, ab);
      return finish(s, x, pdf_area, e.two_sided);
    }
    case EmitterKind::Disk: {
      if (glm::dot(x - e.center, e.normal) <= 0.0f && !e.two_sided) return false;
      const float r = e.radius * std::sqrt(u.x), phi = 2.0f * pi * u.y;
      const Vec3 offset = r * std::cos(phi) * e.tangent + r * std::sin(phi) * e.bitangent;
      s.p = e.center + offset;
      s.p_error = gamma_bound(6) * (glm::abs(e.center) + Vec3(e.radius));
      s.n = e.normal;
      s.radiance = radiance_at(e, textures, Vec2(r / e.radius, phi / (2.0f * pi)));
      return finish(s, x, 1.0f / e.area, e.two_sided);
    }
    case EmitterKind::Sphere: {
      const float one_minus_cos = strategy == LightSampling::SolidAngle ? sphere_cone_one_minus_cos(e.center, e.radius, x) : 0.0f;
      if (one_minus_cos > 0.0f) {
        // a direction in the cone, then its nearest intersection with the sphere
        const Vec3 axis = glm::normalize(e.center - x);
        Vec3 t, b;
        orthonormal_basis(axis, t, b);
        const float omc = u.x * one_minus_cos;  // 1 - cos(theta) of the sample
        const float sin_t = std::sqrt(std::max(0.0f, omc * (2.0f - omc))), cos_t = 1.0f - omc;
        const float phi = 2.0f * pi * u.y;
        const Vec3 w = cos_t * axis + sin_t * (std::cos(phi) * t + std::sin(phi) * b);
        const Vec3 f = x - e.center;
        const float bq = glm::dot(f, w);
        const Vec3 l = f - bq * w;
        const float disc = e.radius * e.radius - glm::dot(l, l);
        const float q = -(bq + std::copysign(std::sqrt(std::max(0.0f, disc)), bq));
        const float c = glm::dot(f, f) - e.radius * e.radius;
        const float t0 = std::min(c / q, q);  // nearer root (both positive from outside)
        const Vec3 hit = x + std::max(t0, 0.0f) * w;
        s.n = glm::normalize(hit - e.center);
        s.p = e.center + e.radius * s.n;
        s.p_error = gamma_bound(5) * glm::abs(e.radius * s.n) + gamma_bound(2) * glm::abs(s.p);
        s.radiance = radiance_at(e, textures, Vec2(0.0f));
        s.pdf = 1.0f / (2.0f * pi * one_minus_cos);
        if (!finish(s, x, 0.0f, e.two_sided)) return false;
        s.wi = w;  // the sampled direction itself (the point is its projection)
        return true;
      }
      s.n = uniform_sphere(u);
      s.p = e.center + e.radius * s.n;
      s.p_error = gamma_bound(5) * glm::abs(e.radius * s.n) + gamma_bound(2) * glm::abs(s.p);
      s.radiance = radiance_at(e, textures, Vec2(0.0f));
      return finish(s, x, 1.0f / e.area, e.two_sided);
    }
    case EmitterKind::Triangles: {
      const auto it = std::upper_bound(e.triangle_cdf.begin(), e.triangle_cdf.end(), u_pick);
      const size_t i = std::min(size_t(it - e.triangle_cdf.begin()), e.triangles.size() - 1);
      const EmitterTriangle& t = e.triangles[i];
      return sample_triangle(e, t, t.area / e.area, textures, x, u, strategy, s);
    }
  }
  return false;
}

}  // namespace lancer
