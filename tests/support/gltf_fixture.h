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
