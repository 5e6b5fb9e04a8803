// GGX evaluation and visible-normal sampling.
#include "lancer/bsdf/microfacet.h"

#include <algorithm>
#include <cmath>

namespace lancer::ggx {

float d(const Vec3& h, float alpha) {
  // 1 / (pi a^2 cos^4 (1 + tan^2 / a^2)^2), without the cancellation of cos^2 (a^2 - 1) + 1,
  // which loses everything near the peak of a nearly smooth lobe
  const float cos2 = h.z * h.z;
  if (h.z <= 0.0f) return 0.0f;
  const float tan2 = std::max(0.0f, h.x * h.x + h.y * h.y) / cos2;
  const float a2 = alpha * alpha;
  const float e = 1.0f + tan2 / a2;
  return 1.0f / (pi * a2 * cos2 * cos2 * e * e);
}

float lambda(const Vec3& w, float alpha) {
  const float cos2 = w.z * w.z;
  if (cos2 <= 0.0f) return 1e30f;
  const float tan2 = std::max(0.0f, 1.0f - cos2) / cos2;
  return 0.5f * (-1.0f + std::sqrt(1.0f + alpha * alpha * tan2));
}

Vec3 sample_visible_normal(const Vec3& wo, float alpha, const Vec2& u) {
  // stretch, sample the projected hemisphere, unstretch
  const Vec3 vh = glm::normalize(Vec3(alpha * wo.x, alpha * wo.y, wo.z));
  const float lensq = vh.x * vh.x + vh.y * vh.y;
  const Vec3 t1 = lensq > 0.0f ? Vec3(-vh.y, vh.x, 0.0f) / std::sqrt(lensq) : Vec3(1.0f, 0.0f, 0.0f);
  const Vec3 t2 = glm::cross(vh, t1);
  const float r = std::sqrt(u.x), phi = 2.0f * pi * u.y;
  const float p1 = r * std::cos(phi);
  float p2 = r * std::sin(phi);
  const float s = 0.5f * (1.0f + vh.z);
  p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * p2;
  const Vec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
  return glm::normalize(Vec3(alpha * nh.x, alpha * nh.y, std::max(1e-6f, nh.z)));
}

float visible_normal_pdf(const Vec3& wo, const Vec3& h, float alpha) {
  if (wo.z <= 0.0f) return 0.0f;
  return g1(wo, alpha) * std::max(0.0f, glm::dot(wo, h)) * d(h, alpha) / wo.z;
}

float reflection_pdf(const Vec3& wo, const Vec3& wi, float alpha) {
  const Vec3 sum = wo + wi;
  if (wo.z <= 0.0f || wi.z <= 0.0f || glm::dot(sum, sum) == 0.0f) return 0.0f;
  const Vec3 h = glm::normalize(sum);
  const float wo_h = glm::dot(wo, h);
  return wo_h > 0.0f ? visible_normal_pdf(wo, h, alpha) / (4.0f * wo_h) : 0.0f;
}

}  // namespace lancer::ggx
