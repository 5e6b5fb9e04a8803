// `lancer info SCENE`: counts of shapes, triangles, lights and materials, and world bounds.
#include "app/commands.h"
#include "lancer/io/scene_json.h"
#include "lancer/io/scene_loader.h"

#include <fmt/format.h>

#include <memory>

namespace lancer::app {

Command add_info_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info", "Print what a scene contains");
  cmd->add_option("scene", *path, "Scene file (.json, .gltf, .glb); the built-in scene when omitted");
  return [path] {
    const Scene scene = path->empty() ? default_scene() : load_scene(*path);
    const SceneSummary s = scene.summary();
    fmt::print("scene:      {}\n", scene.source);
    fmt::print("shapes:     {} ({} spheres, {} instanced)\n", s.shapes, s.spheres, s.instanced_shapes);
    fmt::print("triangles:  {} ({} unique)\n", s.triangles, s.unique_triangles);
    fmt::print("lights:     {}\n", s.lights);
    fmt::print("materials:  {}\n", s.materials);
    if (!s.bounds.empty()) {
      fmt::print("bounds:     [{:.6g}, {:.6g}, {:.6g}] - [{:.6g}, {:.6g}, {:.6g}]\n", s.bounds.lo.x, s.bounds.lo.y,
                 s.bounds.lo.z, s.bounds.hi.x, s.bounds.hi.y, s.bounds.hi.z);
    }
    fmt::print("image:      {}x{}, {} spp, max depth {}\n", scene.render.width, scene.render.height, scene.render.spp,
               scene.render.max_depth);
    return 0;
  };
}

}  // namespace lancer::app
