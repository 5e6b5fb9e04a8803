// `lancer info` for glTF files: cameras (with the nodes that place them), scenes, extensions.
#include "io/gltf/gltf_context.h"
#include "lancer/core/log.h"

#include <cmath>

namespace lancer {

GltfInfo inspect_gltf(const std::string& path) {
  GltfOptions options;
  options.ignore_required_extensions = true;  // list them rather than refuse the file
  struct Quiet {  // the lists say what is ignored: no warnings while reading
    Quiet() { set_warnings_enabled(false); }
    ~Quiet() { set_warnings_enabled(true); }
  } quiet;
  const tinygltf::Model model = gltf::read_model(path, options);
  GltfInfo info;
  for (size_t i = 0; i < model.cameras.size(); ++i) {
    const tinygltf::Camera& c = model.cameras[i];
    GltfInfo::Camera cam{int(i), c.name, c.type, c.type == "perspective" ? c.perspective.yfov * 180.0 / M_PI : 0.0, {}};
    for (size_t n = 0; n < model.nodes.size(); ++n)
      if (model.nodes[n].camera == int(i)) cam.nodes.push_back(int(n));
    info.cameras.push_back(cam);
  }
  for (size_t i = 0; i < model.scenes.size(); ++i) info.scenes.push_back({int(i), model.scenes[i].name, model.scenes[i].nodes.size()});
  info.default_scene = model.defaultScene;
  for (const std::string& e : model.extensionsUsed) {
    (gltf::supported_extensions.count(e) ? info.extensions_used : info.extensions_ignored).push_back(e);
  }
  info.extensions_required = model.extensionsRequired;
  return info;
}

}  // namespace lancer
