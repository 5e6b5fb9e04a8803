// Arbitrary output variables: what the camera ray's first visible hit was (albedo, shading
// normal, depth, position) and whether there was one (alpha), for denoisers and compositors.
// They are filtered into the film with the colour's filter and weights (film.h).
#pragma once

#include "lancer/bsdf/bsdf.h"
#include "lancer/core/color.h"
#include "lancer/core/math.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lancer {

namespace aov {
constexpr uint8_t albedo = 1;    // albedo.R/G/B
constexpr uint8_t normal = 2;    // normal.X/Y/Z, world space
constexpr uint8_t depth = 4;     // Z, camera-space depth along the view axis
constexpr uint8_t position = 8;  // position.X/Y/Z, world space
constexpr uint8_t alpha = 16;    // A, coverage of primary hits
constexpr uint8_t all = albedo | normal | depth | position | alpha;
}  // namespace aov

/// The camera ray's first visible hit (culled back faces and boundaries that change no medium
/// are looked through), as the integrator finds it.
struct PrimaryHit {
  bool hit = false;
  Rgb albedo{0.0f};     // albedo_of(the hit's BSDF)
  Vec3 normal{0.0f};    // shading normal (normal map applied), turned towards the camera
  Vec3 p{0.0f};         // render space
};

/// One sample's AOV values as the film adds them.
struct AovSample {
  bool hit = false;
  Rgb albedo{0.0f};
  Vec3 normal{0.0f};
  float depth = 0.0f;
  Vec3 position{0.0f};  // world space
};

/// The albedo a denoiser expects (OIDN's guidance), in [0, 1]: diffuse: its reflectance
/// (texture, vertex colour); metal and mirror: the reflectance at normal incidence (F0); glass
/// and thin dielectrics: 1; glTF metallic-roughness: the base colour for its metal and opaque
/// dielectric shares, 1 for its transmitted share.
Rgb albedo_of(const Bsdf& bsdf);

/// The AOV mask for a list such as "albedo,normal,depth" ("Z" = depth); throws UsageError naming
/// an unknown entry.
uint8_t parse_aov_list(const std::string& list);

/// The names in mask, comma-separated ("albedo,normal,depth"); "none" for 0.
std::string aov_list_text(uint8_t mask);

}  // namespace lancer
