// Optional tier (CTest label gltf-assets): every Khronos sample model under ../shared/gltf-assets
// loads, renders at 128x128 without NaN/Inf and is not all black; animated ones (nodes, skins,
// morph weights) also render without NaN/Inf over a one-second shutter. Writes a Markdown report
// of load and render times to the build folder. Skips when the folder is absent.
#include "lancer/core/log.h"
#include "lancer/io/scene_loader.h"
#include "lancer/render/renderer.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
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

}  // namespace
}  // namespace lancer
