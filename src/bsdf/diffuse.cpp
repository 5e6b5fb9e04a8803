// Lambert + normalised Blinn-Phong: (e + 8) / (8 pi) (n.h)^e keeps the highlight's energy bounded.
#include "lancer/bsdf/diffuse.h"

#include <algorithm>
#include <cmath>

namespace lancer {

Rgb eval(const DiffuseBsdf& b, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  if (!(mask & lobe::diffuse) || wi.z <= 0.0f || wo.z <= 0.0f) return Rgb(0.0f);
  Rgb f = b.albedo * inv_pi;
  if (b.exponent > 0.0f && max_component(b.highlight) > 0.0f) {
    const Vec3 h = glm::normalize(wo + wi);
    f += b.highlight * ((b.exponent + 8.0f) / (8.0f * pi) * std::pow(std::max(0.0f, h.z), b.exponent));
  }
  return f * wi.z;
}

float pdf(const DiffuseBsdf&, const Vec3& wo, const Vec3& wi, uint8_t mask) {
  if (!(mask & lobe::diffuse) || wo.z <= 0.0f) return 0.0f;
  return cosine_hemisphere_pdf(wi.z);
}

BsdfSample sample(const DiffuseBsdf& b, const Vec3& wo, float, const Vec2& u2, uint8_t mask) {
  BsdfSample s;
  if (!(mask & lobe::diffuse) || wo.z <= 0.0f) return s;
  s.wi = cosine_hemisphere(u2);
  s.pdf = cosine_hemisphere_pdf(s.wi.z);
  if (!(s.pdf > 0.0f)) return BsdfSample{};
  s.weight = eval(b, wo, s.wi, mask) / s.pdf;
  s.lobe = lobe::diffuse | lobe::reflection;
  return s;
}

}  // namespace lancer
