// Hand-made glTF files for loader tests: a JSON document plus one embedded buffer.
#pragma once

#include <nlohmann/json.hpp>

#include <cstring>
#include <string>
#include <vector>

namespace lancer::test {

struct GltfFixture {
  nlohmann::json j = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", nlohmann::json::array()}}}}};
  std::vector<unsigned char> bin;

  /// Appends raw bytes as a buffer view (4-byte aligned); returns its index.
  int view(const void* data, size_t bytes, int stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (stride) v["byteStride"] = stride;
    bin.insert(bin.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
    j["bufferViews"].push_back(v);
    return int(j["bufferViews"].size() - 1);
  }
  int accessor(nlohmann::json a) {
    j["accessors"].push_back(a);
    return int(j["accessors"].size() - 1);
  }
  /// A float accessor of `type` (SCALAR, VEC2, ... MAT4) holding v.
  int floats(const std::vector<float>& v, const std::string& type);
  /// An integer accessor (componentType 5120-5125) of `type` holding v; each element padded to
  /// 4 bytes (the alignment vertex attributes need) when pad is set.
  int integers(const std::vector<int>& v, int component_type, const std::string& type, bool normalized, bool pad = true);
  /// A textured-material-ready quad: the square [-1, 1]^2 in z = 0 facing +z (corners top-left,
  /// top-right, bottom-right, bottom-left), with extra attributes ({"TEXCOORD_0", accessor} ...).
  int quad_mesh(nlohmann::json attributes, int material);
  /// An image file next to the document (uri) and a texture on it with a REPEAT/LINEAR sampler.
  int texture(const std::string& uri);
  /// A triangle mesh of float positions (and optional indices accessor); returns the mesh index.
  int triangle_mesh(const std::vector<float>& xyz, int indices = -1, int material = -1) {
    const int v = view(xyz.data(), xyz.size() * 4);
    const int pos = accessor({{"bufferView", v}, {"componentType", 5126}, {"count", xyz.size() / 3}, {"type", "VEC3"}});
    nlohmann::json prim = {{"attributes", {{"POSITION", pos}}}};
    if (indices >= 0) prim["indices"] = indices;
    if (material >= 0) prim["material"] = material;
    j["meshes"].push_back({{"primitives", {prim}}});
    return int(j["meshes"].size() - 1);
  }
  void root(nlohmann::json node) {
    j["nodes"].push_back(node);
    j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
  }
  /// The document with the buffer embedded as a data URI.
  std::string text() const;
};

std::string base64(const std::vector<unsigned char>& data);

}  // namespace lancer::test
