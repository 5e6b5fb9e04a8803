// glTF cameras (perspective, orthographic) and KHR_lights_punctual lights on nodes.
#include "io/gltf/gltf_context.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace lancer::gltf {
namespace {

DVec3 point(const DMat4& m, const DVec3& p) { return DVec3(m * glm::dvec4(p, 1.0)); }
DVec3 direction(const DMat4& m, const DVec3& d) { return glm::normalize(DVec3(m * glm::dvec4(d, 0.0))); }

/// Whether camera index `cam` (named `name`) is the one the user asked for.
bool selected(const Context& c, int cam, const std::string& name) {
  if (c.options.camera.empty()) return !c.camera_found;
  char* end = nullptr;
  const long n = std::strtol(c.options.camera.c_str(), &end, 10);
  if (end && *end == '\0' && end != c.options.camera.c_str()) return n == cam;
  return name == c.options.camera;
}

}  // namespace

void read_node_camera(Context& c, const tinygltf::Node& node, int node_index, const DMat4& m) {
  if (node.camera < 0) return;
  if (size_t(node.camera) >= c.model.cameras.size()) {
    throw SceneError(fmt::format("{}: camera {} does not exist", where(c, "nodes", node_index, node.name), node.camera));
  }
  const tinygltf::Camera& g = c.model.cameras[size_t(node.camera)];
  if (!selected(c, node.camera, g.name)) return;
  Camera cam;
  cam.position = point(m, DVec3(0.0));
  const DVec3 forward = direction(m, DVec3(0, 0, -1));
  cam.look_at = cam.position + forward;
  cam.up = direction(m, DVec3(0, 1, 0));
  const std::string at = where(c, "cameras", node.camera, g.name);
  if (g.type == "orthographic") {
    cam.projection = Projection::Orthographic;
    if (!(g.orthographic.ymag > 0.0) || !(g.orthographic.xmag > 0.0)) throw SceneError(at + ": orthographic xmag and ymag must be > 0");
    cam.half_height = float(g.orthographic.ymag);
    cam.near_clip = float(std::max(0.0, g.orthographic.znear));
    c.camera_aspect_width = 512;
    c.camera_aspect_height = std::max(1, int(std::lround(512.0 * g.orthographic.ymag / g.orthographic.xmag)));
  } else {
    if (!(g.perspective.yfov > 0.0 && g.perspective.yfov < M_PI)) throw SceneError(at + ": perspective yfov must be in (0, pi)");
    cam.fov_y_degrees = float(glm::degrees(g.perspective.yfov));
    cam.near_clip = float(std::max(0.0, g.perspective.znear));
    if (g.perspective.aspectRatio > 0.0) {
      c.camera_aspect_width = 512;
      c.camera_aspect_height = std::max(1, int(std::lround(512.0 / g.perspective.aspectRatio)));
    }
  }
  // thin lens from extras: {"lancer": {"aperture_radius": r, "focus_distance": d, "blades": n}}
  if (g.extras.IsObject() && g.extras.Has("lancer")) {
    const tinygltf::Value& l = g.extras.Get("lancer");
    cam.aperture_radius = float(ext_number(l, "aperture_radius", 0.0));
    cam.focus_distance = float(ext_number(l, "focus_distance", 0.0));
    cam.blades = int(ext_number(l, "blades", 0.0));
    if (cam.aperture_radius < 0.0f || cam.focus_distance < 0.0f || cam.blades < 0) {
      throw SceneError(at + ": extras.lancer: aperture_radius, focus_distance and blades must be >= 0");
    }
  }
  if (cam.focus_distance == 0.0f && cam.aperture_radius > 0.0f) cam.focus_distance = 1.0f;  // glTF has no look_at
  c.camera = cam;
  c.camera_found = true;
}

void read_node_light(Context& c, const tinygltf::Node& node, int node_index, const DMat4& m) {
  const auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end() || !it->second.Has("light")) return;
  const int index = it->second.Get("light").GetNumberAsInt();
  if (index < 0 || size_t(index) >= c.model.lights.size()) {
    throw SceneError(fmt::format("{}: KHR_lights_punctual light {} does not exist", where(c, "nodes", node_index, node.name), index));
  }
  const tinygltf::Light& g = c.model.lights[size_t(index)];
  Light l;
  l.name = g.name;
  const Rgb color = g.color.size() == 3 ? Rgb(float(g.color[0]), float(g.color[1]), float(g.color[2])) : Rgb(1.0f);
  // photometric (cd, lx) to radiometric (W/sr, W/m^2): the same factor for every light type
  if (!(c.options.lumens_per_watt > 0.0)) throw SceneError(fmt::format("{}: lumens per watt must be > 0", c.file));
  l.intensity = color * float(g.intensity / c.options.lumens_per_watt);
  l.position = point(m, DVec3(0.0));
  l.direction = direction(m, DVec3(0, 0, -1));
  l.range = g.range > 0.0 ? float(g.range) : 0.0f;
  if (g.type == "directional") {
    l.kind = LightKind::Directional;
  } else if (g.type == "spot") {
    l.kind = LightKind::Spot;
    const double outer = g.spot.outerConeAngle, inner = g.spot.innerConeAngle;
    if (!(outer > 0.0 && outer <= M_PI / 2 && inner >= 0.0 && inner < outer)) {
      throw SceneError(fmt::format("{}: spot cone angles must satisfy 0 <= inner < outer <= pi/2", where(c, "KHR_lights_punctual.lights", index, g.name)));
    }
    l.cos_inner = float(std::cos(inner));
    l.cos_outer = float(std::cos(outer));
  } else if (g.type == "point") {
    l.kind = LightKind::Point;
  } else {
    throw SceneError(fmt::format("{}: unknown light type \"{}\"", where(c, "KHR_lights_punctual.lights", index, g.name), g.type));
  }
  c.scene.lights.push_back(l);
}

}  // namespace lancer::gltf
