// Optional tier (CTest label gltf-assets): every Khronos sample model under ../shared/gltf-assets
// loads, renders at 128x128 without NaN/Inf and is not all black (a smoke test), animated ones
// (nodes, skins, morph weights) also over a one-second shutter; and, a check of
// correctness by invariance, every model mirrored as a whole (its nodes, lights and camera under
// scale (-1, 1, 1)) renders the mirror image of itself: what depends on handedness (tangent
// frames and their sign, winding, culling, normal maps) must not change the picture. Writes a
// Markdown report of load and render times to the build folder. Skips when the folder is absent.
#include "lancer/core/log.h"
#include "lancer/io/image_writer.h"
#include "lancer/io/scene_loader.h"
#include "lancer/render/renderer.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace lancer {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> models(const fs::path& root) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".gltf" || ext == ".glb") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Whether the file's JSON (a .gltf, or a .glb's JSON chunk) has an "animations" array.
bool has_animations(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.find("\"animations\"") != std::string::npos;
}

TEST(GltfAssets, EveryModelLoadsAndRendersPlausibly) {
  const fs::path root = fs::path(LANCER_SOURCE_DIR) / ".." / "shared" / "gltf-assets";
  if (!fs::is_directory(root)) GTEST_SKIP() << root << " is absent: the glTF sample-model tier is skipped";
  using Clock = std::chrono::steady_clock;
  std::string report = "| model | triangles | load + BVH (s) | render 128x128, 16 spp (s) | Mrays/s | max pixel |\n|---|---|---|---|---|---|\n";
  set_warnings_enabled(false);
  const auto files = models(root);
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const auto t0 = Clock::now();
    Scene scene = load_scene(file.string());
    scene.render.width = scene.render.height = 128;
    scene.render.spp = 16;
    scene.commit();
    const double load = std::chrono::duration<double>(Clock::now() - t0).count();
    const RenderOutput out = render_image(scene, {});
    EXPECT_EQ(out.counts.nonfinite_samples, 0u);
    float max_pixel = 0.0f;
    bool finite = true;
    for (float v : out.film.rgb()) {
      finite &= std::isfinite(v);
      max_pixel = std::max(max_pixel, v);
    }
    EXPECT_TRUE(finite);
    EXPECT_GT(max_pixel, 0.01f) << "all black";
    // animated models: again with motion blur over [0, 1] s (node, joint and weight animations)
    if (has_animations(file)) {
      GltfOptions shutter;
      shutter.shutter_close = 1.0;
      Scene moving = load_scene(file.string(), shutter);
      moving.render.width = moving.render.height = 64;
      moving.render.spp = 4;
      moving.commit();
      EXPECT_EQ(render_image(moving, {}).counts.nonfinite_samples, 0u) << "with motion blur";
    }
    report += fmt::format("| {} | {} | {:.3f} | {:.3f} | {:.1f} | {:.3f} |\n", fs::relative(file, root).string(),
                          scene.summary().triangles, load, out.seconds, double(out.counts.total()) * 1e-6 / out.seconds, max_pixel);
  }
  set_warnings_enabled(true);
  std::ofstream(fs::path(LANCER_BINARY_DIR) / "gltf-assets-report.md") << report;
  std::printf("%s", report.c_str());
}

/// The scene mirrored in x as a whole: shapes, lights, camera (whose image then mirrors too).
void mirror_scene(Scene& s) {
  const DMat4 m = glm::scale(DMat4(1.0), DVec3(-1.0, 1.0, 1.0));
  for (Shape& sh : s.shapes) sh.world_from_object = m * sh.world_from_object;
  for (Light& l : s.lights) {
    l.position.x = -l.position.x;
    l.direction.x = -l.direction.x;
  }
  s.camera.position.x = -s.camera.position.x;
  s.camera.look_at.x = -s.camera.look_at.x;
  s.camera.up.x = -s.camera.up.x;
}

TEST(GltfAssets, EveryModelMirroredAsAWholeRendersItsMirrorImage) {
  const fs::path root = fs::path(LANCER_SOURCE_DIR) / ".." / "shared" / "gltf-assets";
  if (!fs::is_directory(root)) GTEST_SKIP() << root << " is absent: the glTF sample-model tier is skipped";
  set_warnings_enabled(false);
  int compared = 0;
  const char* only = std::getenv("LANCER_GLTF_ASSET");  // one model, for a closer look
  for (const fs::path& file : models(root)) {
    if (only && file.string().find(only) == std::string::npos) continue;
    SCOPED_TRACE(file.string());
    auto load = [&](bool mirrored, bool& skip) {
      GltfOptions o;
      o.default_lights = false;
      Scene scene = load_scene(file.string(), o);
      // motion keys cannot carry the mirror (none of these models moves at time 0)
      for (const Shape& sh : scene.shapes) skip |= !sh.motion.empty();
      for (const Material& m : scene.materials) skip |= m.alpha_mode == AlphaMode::Blend;
      // lights that are symmetric under the mirror: from the camera and from above (delta
      // lights: no light-sampling noise)
      Light key, top;
      key.kind = top.kind = LightKind::Directional;
      key.direction = glm::normalize(scene.camera.look_at - scene.camera.position);
      key.intensity = Rgb(1.5f);
      top.direction = DVec3(0, -1, 0);
      top.intensity = Rgb(0.8f);
      scene.lights.push_back(key);
      scene.lights.push_back(top);
      if (mirrored) mirror_scene(scene);
      scene.render.width = scene.render.height = 48;
      scene.render.spp = 16;
      scene.render.sampler = "regular";  // the same grid in every pixel: symmetric under the mirror
      scene.render.max_depth = 0;        // direct light from delta lights only: no sampling noise
      scene.render.light_samples = 0;    // (emissive surfaces are seen, not sampled as lights)
      scene.commit();
      return render_image(scene, render_options_for(scene.render)).film;
    };
    bool skip = false;
    const Film a = load(false, skip);
    if (skip) continue;
    const Film b = load(true, skip);
    // pixel by pixel: with delta lights only and the same sample grid in every pixel, the two
    // images agree but for rounding at silhouettes and texel edges (at most 12 pixels of 2304 in
    // these models); a handedness error (a normal map's relief inverted, a face culled on the
    // wrong side) changes 140-300 of them (measured with the bitangent flip of mirrored
    // transforms undone). BLEND coverage is hashed per ray, so models with BLEND materials are
    // left out of the count.
    double mean = 0.0;
    for (float v : a.rgb()) mean += v;
    mean /= double(a.rgb().size());
    int bad = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        const float p = a.pixel(x, y).g, q = b.pixel(47 - x, y).g;
        bad += std::abs(p - q) > 2e-2f * std::max(p, q) + 1e-3f * float(mean);
      }
    std::printf("%s: %d pixels differ\n", file.filename().string().c_str(), bad);
    if (only) {  // for a closer look: both images, the mirrored one flipped back
      write_image((fs::temp_directory_path() / "mirror-a.exr").string(), a.to_image(), {}, 0.0f);
      Image flipped = b.to_image();
      for (int y = 0; y < flipped.height; ++y)
        for (int x = 0; x < flipped.width; ++x)
          for (int c = 0; c < flipped.channel_count(); ++c) flipped.at(x, y, c) = b.to_image().at(flipped.width - 1 - x, y, c);
      write_image((fs::temp_directory_path() / "mirror-b.exr").string(), flipped, {}, 0.0f);
    }
    EXPECT_LE(bad, 23) << "pixels (of 2304) that differ from the mirror image";
    ++compared;
  }
  set_warnings_enabled(true);
  if (!only) EXPECT_GT(compared, 20);  // of 28 (2 with BLEND materials)
}

}  // namespace
}  // namespace lancer
