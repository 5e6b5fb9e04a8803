// glTF mesh primitives to triangle meshes: attributes (any TEXCOORD_n, COLOR_0, and the integer
// and normalised types KHR_mesh_quantization allows, which the accessors decode), indices.
#include "io/gltf/gltf_primitive.h"

#include "io/gltf/gltf_accessor.h"
#include "io/gltf/gltf_mesh_tangents.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>

namespace lancer::gltf {
namespace {

std::vector<Vec2> read_uvs(Context& c, const tinygltf::Primitive& p, int set, size_t nv, const std::string& at) {
  const std::string name = fmt::format("TEXCOORD_{}", set);
  int a = attribute(p, name);
  if (a < 0 && set != 0 && attribute(p, "TEXCOORD_0") >= 0) {
    warn_once("gltf-texcoord-missing", fmt::format("{}: the material reads {}, which the primitive lacks (TEXCOORD_0 used)", at, name));
    a = attribute(p, "TEXCOORD_0");
  }
  std::vector<Vec2> out;
  if (a < 0) return out;
  const std::vector<float> t = read_floats(c.model, a, 2, c.file);
  if (t.size() / 2 != nv) throw SceneError(fmt::format("{}: {} has {} elements, POSITION has {}", at, name, t.size() / 2, nv));
  for (size_t i = 0; i + 1 < t.size(); i += 2) out.emplace_back(t[i], t[i + 1]);
  return out;
}

/// COLOR_0: float, or normalised unsigned byte/short; RGB (alpha 1) or RGBA.
std::vector<Vec4> read_colors(Context& c, int a, size_t nv, const std::string& at) {
  const int n = accessor_components(c.model, a, c.file);
  if (n != 3 && n != 4) throw SceneError(fmt::format("{}: COLOR_0 must be VEC3 or VEC4", at));
  const std::vector<float> v = read_floats(c.model, a, n, c.file, true);
  if (v.size() / size_t(n) != nv) throw SceneError(fmt::format("{}: COLOR_0 has {} elements, POSITION has {}", at, v.size() / size_t(n), nv));
  std::vector<Vec4> out(nv);
  for (size_t i = 0; i < nv; ++i) out[i] = Vec4(v[i * n], v[i * n + 1], v[i * n + 2], n == 4 ? v[i * n + 3] : 1.0f);
  return out;
}

}  // namespace

std::string primitive_where(const Context& c, int mesh, int primitive) {
  return fmt::format("{}, primitive {}", where(c, "meshes", mesh, c.model.meshes[size_t(mesh)].name), primitive);
}

int attribute(const tinygltf::Primitive& p, const std::string& name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

TriangleMesh read_primitive(Context& c, int mesh_index, int prim_index) {
  const tinygltf::Mesh& gm = c.model.meshes[size_t(mesh_index)];
  const tinygltf::Primitive& p = gm.primitives[size_t(prim_index)];
  const std::string at = primitive_where(c, mesh_index, prim_index);
  if (attribute(p, "POSITION") < 0) throw SceneError(at + ": no POSITION attribute");
  TriangleMesh mesh;
  mesh.name = gm.name;
  const std::vector<float> pos = read_floats(c.model, attribute(p, "POSITION"), 3, c.file);
  for (size_t i = 0; i + 2 < pos.size(); i += 3) mesh.positions.emplace_back(pos[i], pos[i + 1], pos[i + 2]);
  const size_t nv = mesh.positions.size();
  auto same_count = [&](size_t n, const char* name) {
    if (n != nv) throw SceneError(fmt::format("{}: {} has {} elements, POSITION has {}", at, name, n, nv));
  };
  if (attribute(p, "NORMAL") >= 0) {
    const std::vector<float> n = read_floats(c.model, attribute(p, "NORMAL"), 3, c.file);
    same_count(n.size() / 3, "NORMAL");
    for (size_t i = 0; i + 2 < n.size(); i += 3) mesh.normals.emplace_back(n[i], n[i + 1], n[i + 2]);
  }
  // the uv sets the material reads: uvs = the first, uvs1 = the second
  const uint32_t material = material_for(c, p.material);
  const std::vector<int>& sets = c.material_texcoords[p.material];
  mesh.uvs = read_uvs(c, p, sets.empty() ? 0 : sets[0], nv, at);
  if (sets.size() > 1) mesh.uvs1 = read_uvs(c, p, sets[1], nv, at);
  if (attribute(p, "COLOR_0") >= 0) mesh.colors = read_colors(c, attribute(p, "COLOR_0"), nv, at);
  if (p.indices >= 0) {
    mesh.indices = read_indices(c.model, p.indices, c.file);
    for (size_t i = 0; i < mesh.indices.size(); ++i) {
      if (mesh.indices[i] >= nv) {
        throw SceneError(fmt::format("{}: index {} (element {} of accessors[{}]) is past the vertex count {}", at,
                                     mesh.indices[i], i, p.indices, nv));
      }
    }
  } else {
    for (uint32_t i = 0; i < nv; ++i) mesh.indices.push_back(i);
  }
  mesh.indices.resize(mesh.indices.size() / 3 * 3);
  const Material& m = c.scene.materials[material];
  if (m.normal_texture >= 0 && attribute(p, "TANGENT") >= 0) {
    const std::vector<float> t = read_floats(c.model, attribute(p, "TANGENT"), 4, c.file);
    same_count(t.size() / 4, "TANGENT");
    for (size_t i = 0; i + 3 < t.size(); i += 4) mesh.tangents.emplace_back(t[i], t[i + 1], t[i + 2], t[i + 3] < 0 ? -1.0f : 1.0f);
    transform_tangents(mesh, m.normal_uv);
  }
  return mesh;
}

void finish_tangents(const Context& c, TriangleMesh& mesh, uint32_t material) {
  const Material& m = c.scene.materials[material];
  if (m.normal_texture >= 0 && mesh.tangents.empty()) generate_tangents(mesh, m.normal_uv);
}

uint32_t primitive_mesh(Context& c, int mesh_index, int prim_index) {
  const auto key = std::make_pair(mesh_index, prim_index);
  if (auto it = c.primitives.find(key); it != c.primitives.end()) return it->second;
  TriangleMesh mesh = read_primitive(c, mesh_index, prim_index);
  finish_tangents(c, mesh, material_for(c, c.model.meshes[size_t(mesh_index)].primitives[size_t(prim_index)].material));
  const uint32_t id = uint32_t(c.scene.meshes.size());
  c.scene.meshes.push_back(std::move(mesh));
  c.primitives[key] = id;
  return id;
}

}  // namespace lancer::gltf
