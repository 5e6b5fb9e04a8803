// Dispatch over the light kinds.
#include "lancer/light/light.h"

namespace lancer {
namespace {

template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

template <typename L>
constexpr bool is_delta_kind = std::is_same_v<L, PointLight> || std::is_same_v<L, SpotLight> || std::is_same_v<L, DirectionalLight>;
/// Lights on surfaces of the scene (they have an AreaEmission).
template <typename L>
constexpr bool is_area = !is_delta_kind<L> && !std::is_same_v<L, EnvironmentLight>;

}  // namespace

bool is_delta(const RenderLight& l) {
  return std::visit([](const auto& k) { return is_delta_kind<std::decay_t<decltype(k)>>; }, l);
}

const AreaEmission* area_emission(const RenderLight& l) {
  return std::visit(
      [](const auto& k) -> const AreaEmission* {
        if constexpr (is_area<std::decay_t<decltype(k)>>) return &k.emission;
        else return nullptr;
      },
      l);
}

float power(const RenderLight& l) {
  return std::visit([](const auto& k) { return power(k); }, l);
}

LightSample sample_light(const RenderLight& l, const std::vector<Texture>& textures, const Vec3& x, const Vec2& u,
                         float u_pick, LightSampling strategy) {
  return std::visit(Overloaded{[&](const PointLight& k) { return sample(k, x); },
                               [&](const SpotLight& k) { return sample(k, x); },
                               [&](const DirectionalLight& k) { return sample(k, x); },
                               [&](const TriangleMeshLight& k) { return sample(k, textures, x, u, u_pick, strategy); },
                               [&](const EnvironmentLight& k) { return sample(k, u); },
                               [&](const auto& k) { return sample(k, textures, x, u, strategy); }},
                    l);
}

float light_pdf(const RenderLight& l, const Vec3& x, const LightHit& y, LightSampling strategy) {
  return std::visit(
      [&](const auto& k) -> float {
        if constexpr (is_area<std::decay_t<decltype(k)>>) return pdf(k, x, y, strategy);
        else return 0.0f;
      },
      l);
}

float light_pdf_direction(const RenderLight& l, const Vec3& x, const Vec3& wi, LightSampling strategy) {
  return std::visit(
      [&](const auto& k) -> float {
        using L = std::decay_t<decltype(k)>;
        if constexpr (is_area<L>) {
          LightHit hit;
          return intersect(k, x, wi, hit) ? pdf(k, x, hit, strategy) : 0.0f;
        } else if constexpr (std::is_same_v<L, EnvironmentLight>) {
          return pdf_direction(k, wi);
        } else {
          return 0.0f;
        }
      },
      l);
}

}  // namespace lancer
