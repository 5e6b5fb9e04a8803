// The BSDF a material has at a shading point: its factors times its textures there, in the
// material kind's plain form (bsdf/). Dielectric interfaces take the relative index of the
// crossing, which the media the ray travels through decide.
#pragma once

#include "lancer/bsdf/bsdf.h"
#include "lancer/render/shading_point.h"

namespace lancer {

/// Below this perceptual roughness a surface is a delta lobe (mirror, glass), traced by splitting.
constexpr float smooth_roughness = 0.01f;

/// GGX alpha for a perceptual roughness: roughness^2 (>= 1e-4), 0 below smooth_roughness.
inline float ggx_alpha(float roughness) { return roughness < smooth_roughness ? 0.0f : std::max(roughness * roughness, 1e-4f); }

/// Whether a ray crossing the material's surface enters or leaves a medium (a refracting
/// interface); thin walls and opaque surfaces do not.
inline bool is_medium_boundary(const Material& m) {
  return m.kind == MaterialKind::Dielectric || (m.kind == MaterialKind::Pbr && m.transmission > 0.0f && !m.thin_walled);
}

/// Surfaces that let light through: their back faces are never black or culled.
inline bool transmissive(const Material& m) {
  return m.kind == MaterialKind::Dielectric || (m.kind == MaterialKind::Pbr && m.transmission > 0.0f);
}

/// What a clear coat lets through at sp towards wo, 1 - c Fc: it dims the emission below it
/// (KHR_materials_clearcoat); 1 without a coat.
float clearcoat_transmittance(const Material& m, const ShadingPoint& sp, const std::vector<Texture>& textures);

/// The BSDF of m at sp (a ClearcoatBsdf over the glTF one when m has a coat there); eta = eta_t / eta_i of the crossing for medium boundaries (else unused).
Bsdf make_bsdf(const Material& m, const ShadingPoint& sp, const std::vector<Texture>& textures, float eta);

}  // namespace lancer
