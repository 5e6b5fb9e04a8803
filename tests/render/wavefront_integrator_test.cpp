// The wavefront integrator against the recursive one. Both estimate the same integral with the
// same sampler dimensions per path vertex and add each path's terms in the same order, so the
// films must be equal bit for bit: an invariance between two schedules of the same transport
// (the reference is lancer's recursive integrator, itself checked against closed forms and
// Mitsuba elsewhere). Also: the wavefront film is bit-identical across threads and tile sizes,
// and what it does not handle (motion blur, glossy bounces) goes to the recursive integrator.
#include "lancer/io/scene_json.h"
#include "lancer/io/scene_loader.h"
#include "lancer/render/renderer.h"
#include "lancer/scene/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace lancer {
namespace {

Scene small_scene(const std::string& name, int spp = 4) {
  SceneOverrides sets;
  if (name == "knot.json") {
    // the knot mesh is generated at build time next to the lancer binary, not this test's
    const std::string knot = (std::filesystem::path(LANCER_BINARY).parent_path() / "scenes/meshes/generated/knot.obj").string();
    for (int i = 1; i <= 3; ++i) sets.push_back("shapes[" + std::to_string(i) + "].file=\"" + knot + "\"");
  }
  Scene s = load_scene(std::string(LANCER_SOURCE_DIR) + "/scenes/" + name, {}, sets);
  s.render.width = 48, s.render.height = 40, s.render.spp = spp, s.render.seed = 5;
  s.commit();
  return s;
}

RenderOptions options(const Scene& s, bool wavefront, int threads = 2, int tile = 16) {
  RenderOptions o = render_options_for(s.render);
  o.wavefront = wavefront;
  o.threads = threads;
  o.tile_size = tile;
  o.track_variance = true;
  o.aovs = aov::all;
  return o;
}

float max_abs_difference(const Image& a, const Image& b) {
  float d = 0.0f;
  for (size_t i = 0; i < a.pixels.size(); ++i) d = std::max(d, std::abs(a.pixels[i] - b.pixels[i]));
  return d;
}

TEST(WavefrontIntegrator, EqualsTheRecursiveIntegrator) {
  // dof: thin lens; glass-absorption.gltf: nested absorbing media; textured.gltf: textures. The
  // glTF materials' rough lobes send some samples to the recursive integrator (they count their
  // rays twice); the native scenes have none
  for (const char* name : {"cornell.json", "cornell-area.json", "knot.json", "whitted.json", "penumbra.json", "dof.json",
                           "glass-absorption.gltf", "textured.gltf"}) {
    const Scene s = small_scene(name);
    const RenderOutput recursive = render_image(s, options(s, false));
    const RenderOutput wave = render_image(s, options(s, true));
    EXPECT_TRUE(wave.note.empty()) << name << ": " << wave.note;
    const bool gltf = std::string(name).find(".gltf") != std::string::npos;
    if (!gltf) EXPECT_EQ(wave.counts.recursive_paths, 0u) << name;
    const Image a = recursive.film.to_state_image(), b = wave.film.to_state_image();
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(max_abs_difference(a, b), 0.0f) << name;
    EXPECT_TRUE(a.pixels == b.pixels) << name;  // AOV and variance sums too
    if (gltf) continue;
    // the same queries, only grouped otherwise
    EXPECT_EQ(wave.counts.camera, recursive.counts.camera) << name;
    EXPECT_EQ(wave.counts.shadow, recursive.counts.shadow) << name;
    EXPECT_EQ(wave.counts.reflection, recursive.counts.reflection) << name;
    EXPECT_EQ(wave.counts.refraction, recursive.counts.refraction) << name;
  }
}

TEST(WavefrontIntegrator, EqualsTheRecursiveIntegratorWhenGlassChoosesOneLobe) {
  // past split_depth a hash of the path, not the order of tracing, draws the lobe: breadth-first
  // and depth-first schedules choose alike
  for (const char* name : {"cornell-area.json", "knot.json", "whitted.json"}) {
    Scene s = small_scene(name);
    s.render.split_depth = 1;
    const RenderOutput recursive = render_image(s, options(s, false));
    const RenderOutput wave = render_image(s, options(s, true));
    EXPECT_TRUE(recursive.film.to_state_image().pixels == wave.film.to_state_image().pixels) << name;
    EXPECT_EQ(wave.counts.refraction, recursive.counts.refraction) << name;
    // and it traces fewer rays than splitting at every depth
    Scene full = small_scene(name);
    EXPECT_LT(recursive.counts.reflection + recursive.counts.refraction,
              render_image(full, options(full, false)).counts.reflection + render_image(full, options(full, false)).counts.refraction)
        << name;
  }
}

TEST(WavefrontIntegrator, BitIdenticalAcrossThreadsAndTiles) {
  for (const char* filter : {"box", "gaussian"}) {
    Scene s = load_scene(std::string(LANCER_SOURCE_DIR) + "/scenes/cornell-area.json");
    s.render.width = 40, s.render.height = 30, s.render.spp = 5, s.render.seed = 2;
    s.render.filter = filter;
    s.commit();
    const Image first = render_image(s, options(s, true, 1, 16)).film.to_state_image();
    for (auto [threads, tile] : {std::pair{2, 16}, std::pair{2, 5}, std::pair{1, 64}}) {
      const Image other = render_image(s, options(s, true, threads, tile)).film.to_state_image();
      EXPECT_TRUE(other.pixels == first.pixels) << filter << " threads " << threads << " tile " << tile;
    }
  }
}

TEST(WavefrontIntegrator, UnsupportedFeaturesFallBackToTheRecursiveIntegrator) {
  {
    // motion blur: the whole image by the recursive integrator, said in the note
    const Scene s = small_scene("motion.json", 2);
    const RenderOutput recursive = render_image(s, options(s, false));
    const RenderOutput wave = render_image(s, options(s, true));
    EXPECT_NE(wave.note.find("motion blur"), std::string::npos) << wave.note;
    EXPECT_TRUE(wave.film.to_state_image().pixels == recursive.film.to_state_image().pixels);
  }
  {
    // glossy bounces: those samples by the recursive integrator, the others by the wavefront
    const Scene s = small_scene("glossy.json", 2);
    const RenderOutput recursive = render_image(s, options(s, false));
    const RenderOutput wave = render_image(s, options(s, true));
    EXPECT_TRUE(wave.note.empty()) << wave.note;
    EXPECT_GT(wave.counts.recursive_paths, 0u);
    EXPECT_LT(wave.counts.recursive_paths, uint64_t(48 * 40 * 2));
    EXPECT_TRUE(wave.film.to_state_image().pixels == recursive.film.to_state_image().pixels);
  }
}

}  // namespace
}  // namespace lancer
