// Writes lancer's own glTF sample scenes (embedded buffers and images as data URIs).
// Usage: lancer-mkgltf OUT_DIR  -> cornell-gltf.gltf, textured.gltf, glass-absorption.gltf
#include <OpenImageIO/imageio.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using nlohmann::json;

namespace {

std::string base64(const std::vector<unsigned char>& data) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const unsigned v = (data[i] << 16) | (data[i + 1] << 8) | data[i + 2];
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == data.size()) {
    const unsigned v = data[i] << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == data.size()) {
    const unsigned v = (data[i] << 16) | (data[i + 1] << 8);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

struct Mesh {
  std::vector<glm::vec3> p, n;
  std::vector<glm::vec2> uv;
  std::vector<uint32_t> idx;
};

Mesh quad(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float uv_scale = 1.0f) {
  const glm::vec3 n = glm::normalize(glm::cross(p1 - p0, p3 - p0));
  return {{p0, p1, p2, p3}, {n, n, n, n}, {{0, uv_scale}, {uv_scale, uv_scale}, {uv_scale, 0}, {0, 0}}, {0, 1, 2, 0, 2, 3}};
}

Mesh box(glm::vec3 lo, glm::vec3 hi) {
  Mesh m;
  auto face = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    Mesh q = quad(a, b, c, d);
    const uint32_t base = uint32_t(m.p.size());
    m.p.insert(m.p.end(), q.p.begin(), q.p.end());
    m.n.insert(m.n.end(), q.n.begin(), q.n.end());
    m.uv.insert(m.uv.end(), q.uv.begin(), q.uv.end());
    for (uint32_t i : q.idx) m.idx.push_back(base + i);
  };
  const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z},
                          {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}};
  face(c[0], c[4], c[6], c[2]);
  face(c[5], c[1], c[3], c[7]);
  face(c[0], c[1], c[5], c[4]);
  face(c[6], c[7], c[3], c[2]);
  face(c[1], c[0], c[2], c[3]);
  face(c[4], c[5], c[7], c[6]);
  return m;
}

Mesh uv_sphere(glm::vec3 centre, float r, int seg = 64, int rings = 32) {
  Mesh m;
  for (int j = 0; j <= rings; ++j) {
    const float v = float(j) / rings, theta = v * 3.14159265f;
    for (int i = 0; i <= seg; ++i) {
      const float u = float(i) / seg, phi = u * 6.2831853f;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
      m.p.push_back(centre + r * n);
      m.n.push_back(n);
      m.uv.emplace_back(u, v);
    }
  }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < seg; ++i) {
      const uint32_t a = j * (seg + 1) + i, b = a + seg + 1;
      m.idx.insert(m.idx.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return m;
}

/// Builds one glTF document: meshes go into a single embedded buffer.
struct Doc {
  json j = {{"asset", {{"version", "2.0"}, {"generator", "lancer-mkgltf"}}}, {"scene", 0}, {"scenes", {{{"nodes", json::array()}}}}};
  std::vector<unsigned char> bin;

  int view(const void* data, size_t bytes, int target) {
    while (bin.size() % 4) bin.push_back(0);
    const size_t offset = bin.size();
    bin.insert(bin.end(), (const unsigned char*)data, (const unsigned char*)data + bytes);
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    j["bufferViews"].push_back(v);
    return int(j["bufferViews"].size() - 1);
  }
  int accessor(int view_index, int component, size_t count, const char* type, json extra = json::object()) {
    json a = {{"bufferView", view_index}, {"componentType", component}, {"count", count}, {"type", type}};
    a.update(extra);
    j["accessors"].push_back(a);
    return int(j["accessors"].size() - 1);
  }
  int mesh(const Mesh& m, int material, const std::string& name) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (auto& p : m.p) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const int pos = accessor(view(m.p.data(), m.p.size() * 12, 34962), 5126, m.p.size(), "VEC3",
                             {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
    const int nrm = accessor(view(m.n.data(), m.n.size() * 12, 34962), 5126, m.n.size(), "VEC3");
    const int uv = accessor(view(m.uv.data(), m.uv.size() * 8, 34962), 5126, m.uv.size(), "VEC2");
    const int idx = accessor(view(m.idx.data(), m.idx.size() * 4, 34963), 5125, m.idx.size(), "SCALAR");
    j["meshes"].push_back({{"name", name},
                           {"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}},
                                            {"indices", idx}, {"material", material}}}}});
    return int(j["meshes"].size() - 1);
  }
  int material(json m) {
    j["materials"].push_back(m);
    return int(j["materials"].size() - 1);
  }
  void node(json n) {
    j["nodes"].push_back(n);
    j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
  }
  void add_mesh_node(const Mesh& m, int material, const std::string& name) {
    node({{"name", name}, {"mesh", mesh(m, material, name)}});
  }
  /// A punctual light; `intensity` is given in lancer's W/sr (W/m^2 for directional lights) and
  /// written in glTF's candela (lux), which lancer divides by 683 lm/W when it reads them.
  int light(json l) {
    l["intensity"] = l["intensity"].get<double>() * 683.0;
    j["extensions"]["KHR_lights_punctual"]["lights"].push_back(l);
    return int(j["extensions"]["KHR_lights_punctual"]["lights"].size() - 1);
  }
  int image_png(const std::vector<unsigned char>& png) {
    j["images"].push_back({{"uri", "data:image/png;base64," + base64(png)}});
    j["textures"].push_back({{"source", j["images"].size() - 1}, {"sampler", 0}});
    if (!j.contains("samplers")) j["samplers"] = {{{"wrapS", 10497}, {"wrapT", 10497}}};
    return int(j["textures"].size() - 1);
  }
  void write(const std::string& path) {
    j["buffers"] = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
    std::ofstream(path) << j.dump(1) << "\n";
  }
};

/// A look-at camera node: glTF cameras look down -Z of their node.
json camera_node(glm::vec3 eye, glm::vec3 target, float yfov_degrees, int camera) {
  const glm::vec3 f = glm::normalize(target - eye), r = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0))), u = glm::cross(r, f);
  const glm::quat q = glm::quat_cast(glm::mat3(r, u, -f));
  (void)yfov_degrees;
  return {{"name", "camera"}, {"camera", camera}, {"translation", {eye.x, eye.y, eye.z}}, {"rotation", {q.x, q.y, q.z, q.w}}};
}

json light_node(glm::vec3 pos, glm::vec3 target, int light) {
  const glm::vec3 f = glm::normalize(target - pos);
  const glm::vec3 up = std::abs(f.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  const glm::vec3 r = glm::normalize(glm::cross(f, up)), u = glm::cross(r, f);
  const glm::quat q = glm::quat_cast(glm::mat3(r, u, -f));
  return {{"name", "light"}, {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}},
          {"translation", {pos.x, pos.y, pos.z}}, {"rotation", {q.x, q.y, q.z, q.w}}};
}

void add_camera(Doc& d, glm::vec3 eye, glm::vec3 target, float yfov_degrees) {
  d.j["cameras"].push_back({{"type", "perspective"},
                            {"perspective", {{"yfov", yfov_degrees * 3.14159265 / 180.0}, {"aspectRatio", 1.0}, {"znear", 0.01}}}});
  d.node(camera_node(eye, target, yfov_degrees, int(d.j["cameras"].size() - 1)));
}

json pbr(glm::vec3 c, float metallic, float roughness, json ext = json::object()) {
  json m = {{"pbrMetallicRoughness", {{"baseColorFactor", {c.x, c.y, c.z, 1.0}}, {"metallicFactor", metallic}, {"roughnessFactor", roughness}}}};
  if (!ext.empty()) m["extensions"] = ext;
  return m;
}

std::vector<unsigned char> png_checker(int size, int checks, glm::vec3 a, glm::vec3 b, bool as_metal_rough = false) {
  std::vector<unsigned char> px(size_t(size) * size * 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool odd = ((x * checks / size) + (y * checks / size)) & 1;
      const glm::vec3 c = odd ? b : a;
      for (int k = 0; k < 3; ++k) px[(size_t(y) * size + x) * 3 + k] = (unsigned char)std::lround(255.0f * c[k]);
      if (as_metal_rough) (void)0;
    }
  const std::string tmp = (std::filesystem::temp_directory_path() / ("lancer-mkgltf-" + std::to_string(::getpid()) + ".png")).string();
  auto out = OIIO::ImageOutput::create(tmp);
  out->open(tmp, OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::UINT8));
  out->write_image(OIIO::TypeDesc::UINT8, px.data());
  out->close();
  std::ifstream in(tmp, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::remove(tmp);
  return bytes;
}

void cornell(const std::string& path) {
  Doc d;
  d.j["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_ior"};
  const int white = d.material(pbr({0.75f, 0.75f, 0.75f}, 0, 1, {{"KHR_materials_specular", {{"specularFactor", 0}}}}));
  const int red = d.material(pbr({0.75f, 0.15f, 0.15f}, 0, 1, {{"KHR_materials_specular", {{"specularFactor", 0}}}}));
  const int green = d.material(pbr({0.15f, 0.75f, 0.15f}, 0, 1, {{"KHR_materials_specular", {{"specularFactor", 0}}}}));
  d.j["extensionsUsed"].push_back("KHR_materials_specular");
  const int mirror = d.material(pbr({1, 1, 1}, 1, 0));
  const int glass = d.material(pbr({1, 1, 1}, 0, 0, {{"KHR_materials_transmission", {{"transmissionFactor", 1}}},
                                                    {"KHR_materials_volume", {{"thicknessFactor", 0.7}}},
                                                    {"KHR_materials_ior", {{"ior", 1.5}}}}));
  for (auto& m : d.j["materials"]) m["doubleSided"] = true;
  d.add_mesh_node(quad({-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}), white, "floor");
  d.add_mesh_node(quad({-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1}), white, "ceiling");
  d.add_mesh_node(quad({-1, 0, -1}, {1, 0, -1}, {1, 2, -1}, {-1, 2, -1}), white, "back");
  d.add_mesh_node(quad({-1, 0, 1}, {-1, 0, -1}, {-1, 2, -1}, {-1, 2, 1}), red, "left");
  d.add_mesh_node(quad({1, 0, -1}, {1, 0, 1}, {1, 2, 1}, {1, 2, -1}), green, "right");
  d.add_mesh_node(uv_sphere({-0.45f, 0.35f, -0.35f}, 0.35f), mirror, "mirror_sphere");
  d.add_mesh_node(uv_sphere({0.45f, 0.35f, 0.25f}, 0.35f), glass, "glass_sphere");
  d.node(light_node({0, 1.8f, 0}, {0, 0, 0}, d.light({{"type", "point"}, {"color", {1, 1, 1}}, {"intensity", 3.0}})));
  add_camera(d, {0, 1, 3.4f}, {0, 1, 0}, 40.0f);
  d.write(path);
}

void textured(const std::string& path) {
  Doc d;
  d.j["extensionsUsed"] = {"KHR_lights_punctual"};
  const int checker = d.image_png(png_checker(64, 8, {0.9f, 0.9f, 0.85f}, {0.2f, 0.25f, 0.35f}));
  const int stripes = d.image_png(png_checker(32, 4, {0.85f, 0.35f, 0.1f}, {0.95f, 0.8f, 0.3f}));
  // metallic-roughness map: G = roughness, B = metallic; checks alternate rough dielectric / smooth metal
  const int metal_rough = d.image_png(png_checker(32, 4, {0, 1, 0}, {0, 0, 1}));
  json floor = pbr({1, 1, 1}, 0, 0.8f);
  floor["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", checker}};
  const int floor_m = d.material(floor);
  json boxm = pbr({1, 1, 1}, 1, 1);
  boxm["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", stripes}};
  boxm["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", metal_rough}};
  const int box_m = d.material(boxm);
  const int plastic = d.material(pbr({0.1f, 0.35f, 0.8f}, 0, 0.3f));
  d.add_mesh_node(quad({-3, 0, 3}, {3, 0, 3}, {3, 0, -3}, {-3, 0, -3}, 3.0f), floor_m, "floor");
  d.add_mesh_node(box({-1.4f, 0, -0.6f}, {-0.2f, 1.2f, 0.6f}), box_m, "box");
  d.add_mesh_node(uv_sphere({0.9f, 0.6f, 0.2f}, 0.6f), plastic, "plastic_sphere");
  d.node(light_node({2.5f, 4, 3}, {0, 0.3f, 0}, d.light({{"type", "spot"}, {"color", {1, 0.95f, 0.85f}}, {"intensity", 60.0},
                                                         {"spot", {{"innerConeAngle", 0.3}, {"outerConeAngle", 0.6}}}})));
  d.node(light_node({-3, 5, 2}, {0, 0, 0}, d.light({{"type", "directional"}, {"color", {0.6f, 0.7f, 1}}, {"intensity", 0.8}})));
  add_camera(d, {0.5f, 2.6f, 4.6f}, {0, 0.5f, 0}, 40.0f);
  d.write(path);
}

void glass_absorption(const std::string& path) {
  Doc d;
  d.j["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_ior"};
  const int floor_tex = d.image_png(png_checker(64, 8, {0.85f, 0.85f, 0.85f}, {0.1f, 0.1f, 0.1f}));
  json floor = pbr({1, 1, 1}, 0, 0.9f);
  floor["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", floor_tex}};
  const int floor_m = d.material(floor);
  d.add_mesh_node(quad({-4, 0, 3}, {4, 0, 3}, {4, 0, -3}, {-4, 0, -3}, 4.0f), floor_m, "floor");
  const float distances[3] = {2.0f, 0.6f, 0.2f};
  for (int i = 0; i < 3; ++i) {
    json g = pbr({1, 1, 1}, 0, 0, {{"KHR_materials_transmission", {{"transmissionFactor", 1}}},
                                   {"KHR_materials_volume", {{"thicknessFactor", 1.0}, {"attenuationColor", {0.2, 0.6, 0.9}},
                                                             {"attenuationDistance", distances[i]}}},
                                   {"KHR_materials_ior", {{"ior", 1.5}}}});
    g["doubleSided"] = true;
    const int m = d.material(g);
    const float x = -1.8f + 1.8f * i;
    d.add_mesh_node(box({x - 0.6f, 0.001f, -0.6f}, {x + 0.6f, 1.2f, 0.6f}), m, "block_" + std::to_string(i));
  }
  // a thin-walled tinted sheet: transmission without volume, no bending
  json thin = pbr({0.9f, 0.5f, 0.5f}, 0, 0, {{"KHR_materials_transmission", {{"transmissionFactor", 1}}}});
  thin["doubleSided"] = true;
  d.add_mesh_node(quad({-2.6f, 0.001f, 1.3f}, {2.6f, 0.001f, 1.3f}, {2.6f, 0.5f, 1.3f}, {-2.6f, 0.5f, 1.3f}), d.material(thin), "thin_sheet");
  d.node(light_node({0, 5, 3}, {0, 0, 0}, d.light({{"type", "point"}, {"intensity", 40.0}})));
  d.node(light_node({3, 4, -2}, {0, 0, 0}, d.light({{"type", "directional"}, {"intensity", 0.7}})));
  add_camera(d, {0, 2.2f, 5.5f}, {0, 0.5f, 0}, 38.0f);
  d.j["extensionsRequired"] = {"KHR_materials_volume"};
  d.write(path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: lancer-mkgltf OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  cornell(dir + "/cornell-gltf.gltf");
  textured(dir + "/textured.gltf");
  glass_absorption(dir + "/glass-absorption.gltf");
  return 0;
}
