// AOV names and the albedo of each kind of BSDF.
#include "lancer/render/aov.h"

#include "lancer/core/error.h"

#include <fmt/format.h>

#include <algorithm>

namespace lancer {
namespace {

struct AovName {
  const char* name;
  uint8_t bit;
};
constexpr AovName aov_names[] = {{"albedo", aov::albedo}, {"normal", aov::normal}, {"depth", aov::depth},
                                 {"position", aov::position}, {"alpha", aov::alpha}};

Rgb unit_clamp(const Rgb& c) { return glm::clamp(c, Rgb(0.0f), Rgb(1.0f)); }

Rgb albedo_kind(const DiffuseBsdf& b) { return b.albedo; }
Rgb albedo_kind(const ConductorBsdf& b) { return b.f0; }
Rgb albedo_kind(const DielectricBsdf&) { return Rgb(1.0f); }
Rgb albedo_kind(const ThinDielectricBsdf&) { return Rgb(1.0f); }
Rgb albedo_kind(const GltfPbrBsdf& b) {
  const float dielectric = 1.0f - b.metallic;
  return b.metallic * b.base_color + dielectric * ((1.0f - b.transmission) * b.base_color + Rgb(b.transmission));
}
// a clear coat lets nearly all light through to its base (at most F0 = 4 % at normal incidence)
Rgb albedo_kind(const ClearcoatBsdf& b) { return albedo_kind(b.base); }

}  // namespace

Rgb albedo_of(const Bsdf& bsdf) {
  return unit_clamp(std::visit([](const auto& k) { return albedo_kind(k); }, bsdf));
}

uint8_t parse_aov_list(const std::string& list) {
  uint8_t mask = 0;
  std::string::size_type start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item == "Z" || item == "z") item = "depth";
    if (item == "A" || item == "coverage") item = "alpha";
    const auto it = std::find_if(std::begin(aov_names), std::end(aov_names), [&](const AovName& n) { return item == n.name; });
    if (it == std::end(aov_names)) {
      throw UsageError(fmt::format("--aov: unknown output \"{}\" (expected albedo, normal, depth, position or alpha)", item));
    }
    mask |= it->bit;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return mask;
}

std::string aov_list_text(uint8_t mask) {
  std::string s;
  for (const AovName& n : aov_names)
    if (mask & n.bit) s += (s.empty() ? "" : ",") + std::string(n.name);
  return s.empty() ? "none" : s;
}

}  // namespace lancer
