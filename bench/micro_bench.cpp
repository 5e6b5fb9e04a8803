// Micro-benchmarks (Google Benchmark): ray generation, samplers, BSDF evaluation and sampling,
// light sampling, film accumulation. Run: build/release/bench/lancer_micro_bench
#include "lancer/core/hash.h"
#include "lancer/render/film.h"
#include "lancer/bsdf/bsdf.h"
#include "lancer/bsdf/microfacet.h"
#include "lancer/light/light.h"
#include "lancer/render/sampler.h"
#include "lancer/scene/camera.h"

#include <benchmark/benchmark.h>

namespace lancer {
namespace {

void camera_rays(benchmark::State& state) {
  Camera c;
  c.position = DVec3(0, 1, 3.4);
  c.look_at = DVec3(0, 1, 0);
  c.aperture_radius = state.range(0) ? 0.05f : 0.0f;
  const CameraRays rays(c, 512, 512);
  uint32_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rays.generate(float(i % 512), float((i / 512) % 512), Vec2(unit_float(hash_u32(i)), 0.3f)));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(camera_rays)->Arg(0)->Arg(1)->ArgName("thin_lens");

void sampler_2d(benchmark::State& state) {
  Sampler s(SamplerKind(state.range(0)), 16, 1);
  int i = 0;
  for (auto _ : state) {
    s.start(i & 511, (i >> 9) & 511, i & 15);
    benchmark::DoNotOptimize(s.get_2d());
    ++i;
  }
  state.SetLabel(sampler_name(SamplerKind(state.range(0))));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(sampler_2d)->DenseRange(0, 3);

void gltf_brdf_eval(benchmark::State& state) {
  GltfPbrBsdf p;
  p.base_color = Rgb(0.8f);
  p.metallic = 0.3f;
  p.alpha = 0.16f;
  const Bsdf b = p;
  const Vec3 wo = glm::normalize(Vec3(0.3f, 0.1f, 1.0f));
  uint32_t i = 0;
  for (auto _ : state) {
    const Vec3 wi = glm::normalize(Vec3(unit_float(hash_u32(i)) - 0.5f, unit_float(hash_u32(i + 1)) - 0.5f, 1.0f));
    benchmark::DoNotOptimize(eval(b, wo, wi));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(gltf_brdf_eval);

void ggx_sample(benchmark::State& state) {
  const Vec3 wo = glm::normalize(Vec3(0.5f, 0.2f, 1.0f));
  uint32_t i = 0;
  for (auto _ : state) {
    const Vec3 h = ggx::sample_visible_normal(wo, 0.3f, Vec2(unit_float(hash_u32(i)), unit_float(hash_u32(i + 7))));
    benchmark::DoNotOptimize(ggx::reflection_pdf(wo, 2.0f * glm::dot(wo, h) * h - wo, 0.3f));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(ggx_sample);

void light_sample(benchmark::State& state) {
  RectangleLight r;
  r.corner = Vec3(-0.25f, 1.98f, -0.25f);
  r.edge_u = Vec3(0.5f, 0, 0);
  r.edge_v = Vec3(0, 0, 0.5f);
  r.emission.radiance = Rgb(24.0f);
  prepare(r);
  const RenderLight e = r;
  const LightSampling strategy = state.range(0) ? LightSampling::SolidAngle : LightSampling::Area;
  const std::vector<Texture> none;
  uint32_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sample_light(e, none, Vec3(0.1f, 0.0f, 0.2f), Vec2(unit_float(hash_u32(i)), unit_float(hash_u32(i + 3))),
                                          0.5f, strategy));
    ++i;
  }
  state.SetLabel(light_sampling_name(strategy));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(light_sample)->Arg(0)->Arg(1);

void film_add(benchmark::State& state) {
  Film f(512, 512, state.range(0) != 0);
  uint32_t i = 0;
  for (auto _ : state) {
    f.add(int(i & 511), int((i >> 9) & 511), Rgb(0.5f));
    ++i;
  }
  benchmark::DoNotOptimize(f.pixel(0, 0));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(film_add)->Arg(0)->Arg(1)->ArgName("variance");

}  // namespace
}  // namespace lancer

BENCHMARK_MAIN();
