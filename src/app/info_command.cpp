// `lancer info SCENE`: counts of shapes, triangles, lights and materials, world bounds, and the
// cameras, scenes and extensions a file offers (what --camera and --scene choose from).
#include "app/commands.h"
#include "lancer/io/gltf_loader.h"
#include "lancer/io/scene_json.h"
#include "lancer/io/scene_loader.h"

#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace lancer::app {
namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
  return s.empty() ? "none" : s;
}

void print_gltf_info(const std::string& path) {
  const GltfInfo g = inspect_gltf(path);
  fmt::print("cameras:    {}{}\n", g.cameras.size(), g.cameras.empty() ? " (lancer frames the scene with its own camera)" : "");
  for (const auto& c : g.cameras) {
    std::string nodes;
    for (int n : c.nodes) nodes += fmt::format("{}{}", nodes.empty() ? "" : ", ", n);
    fmt::print("  {}: \"{}\" {}{}, {}\n", c.index, c.name, c.type, c.type == "perspective" ? fmt::format(" {:.4g} deg", c.yfov_degrees) : "",
               nodes.empty() ? "placed by no node" : "node " + nodes);
  }
  fmt::print("scenes:     {} (rendered by default: {})\n", g.scenes.size(), std::max(0, g.default_scene));
  for (const auto& s : g.scenes) fmt::print("  {}: \"{}\" {} root nodes\n", s.index, s.name, s.root_nodes);
  fmt::print("extensions: used {}; ignored {}; required {}\n", joined(g.extensions_used), joined(g.extensions_ignored),
             joined(g.extensions_required));
}

}  // namespace

Command add_info_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info", "Print what a scene contains: geometry, lights, cameras, scenes, extensions");
  cmd->add_option("scene", *path, "Scene file (.json, .gltf, .glb); the built-in scene when omitted");
  return [path] {
    const Scene scene = path->empty() ? default_scene() : load_scene(*path);
    const SceneSummary s = scene.summary();
    fmt::print("scene:      {}\n", scene.source);
    fmt::print("shapes:     {} ({} spheres, {} instanced)\n", s.shapes, s.spheres, s.instanced_shapes);
    fmt::print("triangles:  {} ({} unique)\n", s.triangles, s.unique_triangles);
    fmt::print("lights:     {}{}\n", s.lights, s.emitters ? fmt::format(" (and {} emissive shapes)", s.emitters) : "");
    if (s.lights == 0 && s.emitters == 0) fmt::print("            no lights and no emissive surfaces: renders show the background only\n");
    fmt::print("materials:  {}\n", s.materials);
    if (!s.bounds.empty()) {
      fmt::print("bounds:     [{:.6g}, {:.6g}, {:.6g}] - [{:.6g}, {:.6g}, {:.6g}]\n", s.bounds.lo.x, s.bounds.lo.y,
                 s.bounds.lo.z, s.bounds.hi.x, s.bounds.hi.y, s.bounds.hi.z);
    }
    fmt::print("image:      {}x{}, {} spp, max depth {}\n", scene.render.width, scene.render.height, scene.render.spp,
               scene.render.max_depth);
    std::string ext = std::filesystem::path(*path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".gltf" || ext == ".glb") {
      print_gltf_info(*path);
    } else {
      const Camera& c = scene.camera;
      fmt::print("cameras:    1 (native scene)\n  0: perspective {:.4g} deg at [{:.6g}, {:.6g}, {:.6g}] looking at [{:.6g}, {:.6g}, {:.6g}]\n",
                 c.fov_y_degrees, c.position.x, c.position.y, c.position.z, c.look_at.x, c.look_at.y, c.look_at.z);
      fmt::print("scenes:     1 (native scene)\n");
    }
    return 0;
  };
}

}  // namespace lancer::app
