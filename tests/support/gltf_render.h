// Helpers for glTF image tests: fixtures written to disk and loaded, textures as EXR files,
// small renders compared pixel by pixel.
#pragma once

#include "lancer/io/gltf_loader.h"
#include "support/gltf_fixture.h"

#include <functional>
#include <string>
#include <vector>

namespace lancer::test {

/// Writes the fixture as dir/name.gltf and loads it (warnings silenced).
Scene load_fixture(const GltfFixture& f, const std::string& dir, const std::string& name, GltfOptions options = {});

/// A linear RGBA float EXR of w x h texels, texel(x, y) from the top-left.
void write_texture(const std::string& path, int w, int h, const std::function<Vec4(int, int)>& texel);

/// A camera at (0, 0, 3) looking down -z at the [-1, 1]^2 quad, filling the frame, and a
/// directional light of irradiance E W/m^2 (written as 683 E lux) 45 degrees off -z (so that
/// normal maps show their tangent frame).
void view_quad_from_front(GltfFixture& f, double irradiance = 2.0);

/// The committed scene rendered at size x size, spp samples per pixel: linear RGB.
std::vector<float> render_rgb(Scene& scene, int size, int spp);

struct ImageDiff {
  double max = 0.0, mean = 0.0;
};
ImageDiff image_diff(const std::vector<float>& a, const std::vector<float>& b);

/// The largest minus the smallest value: a render that shows a pattern is not flat.
double value_range(const std::vector<float>& a);

/// Pixel (x, y) of a size x size RGB image.
Vec3 pixel(const std::vector<float>& rgb, int size, int x, int y);

}  // namespace lancer::test
