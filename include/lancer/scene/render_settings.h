// Image and integrator settings read from the scene's render block (the CLI may override them).
#pragma once

#include "lancer/core/color.h"
#include "lancer/light/light_sampling.h"

#include <cstdint>
#include <string>

namespace lancer {

/// How pixel samples are placed (render/sampler.h).
enum class SamplerKind : uint8_t {
  Regular,      // cell centres of a grid (the classic "echantillonnage regulier")
  Stratified,   // jittered strata: correlated multi-jittered (Kensler 2013), any sample count
  Independent,  // uniform random in every dimension
  Sobol,        // Owen-scrambled, shuffled Sobol (0,2)-sequence pairs (Burley 2020)
  ZSobol,       // Owen-scrambled Sobol over Morton-ordered pixels (pbrt-v4; Ahmed & Wonka 2020)
};
/// Parses "regular" / "stratified" / "independent" / "sobol" / "zsobol"; false for anything else.
bool parse_sampler_kind(const std::string& name, SamplerKind& kind);
const char* sampler_name(SamplerKind kind);

/// The pixel reconstruction filter (render/filter.h).
enum class FilterKind : uint8_t { Box, Tent, Gaussian, Mitchell };
/// Parses "box" / "tent" / "gaussian" / "mitchell"; false otherwise.
bool parse_filter_kind(const std::string& name, FilterKind& kind);
const char* filter_name(FilterKind kind);

/// The split_depth that splits every dielectric hit (no depth reaches it; also the largest allowed).
inline constexpr int split_at_every_depth = 100000;

struct RenderSettings {
  int width = 512;
  int height = 512;
  int spp = 16;
  int max_depth = 8;   // primary ray = depth 0; a hit at depth d spawns specular rays if d < max_depth
  /// A dielectric hit at depth d < split_depth traces both its reflected and refracted rays
  /// (Whitted); deeper, one of them, chosen by weight (same mean, fewer rays: docs/sampling.md)
  int split_depth = split_at_every_depth;
  uint32_t seed = 0;
  Rgb background{0.0f};  // radiance of rays that leave the scene
  std::string sampler = "sobol";        // regular, stratified, independent, sobol, zsobol
  std::string filter = "box";           // box, tent, gaussian, mitchell
  float filter_radius = 0.0f;           // pixels; 0 = the filter's customary radius
  int light_samples = 1;                // shadow rays per area light per shading point
  LightSampling light_sampling = LightSampling::Auto;
  int glossy_samples = 4;               // lobe rays at the first glossy hit of a path
  double shutter_open = 0.0;            // seconds; motion is blurred over [open, close]
  double shutter_close = 0.0;
};

}  // namespace lancer
