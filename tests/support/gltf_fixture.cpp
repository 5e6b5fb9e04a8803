// glTF fixture serialisation.
#include "support/gltf_fixture.h"

namespace lancer::test {

std::string base64(const std::vector<unsigned char>& data) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const unsigned v = (unsigned(data[i]) << 16) | (unsigned(data[i + 1]) << 8) | data[i + 2];
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == data.size()) {
    const unsigned v = unsigned(data[i]) << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == data.size()) {
    const unsigned v = (unsigned(data[i]) << 16) | (unsigned(data[i + 1]) << 8);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

namespace {

int components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  return 16;
}

}  // namespace

int GltfFixture::floats(const std::vector<float>& v, const std::string& type) {
  const int bv = view(v.data(), v.size() * 4);
  return accessor({{"bufferView", bv}, {"componentType", 5126}, {"count", v.size() / size_t(components(type))}, {"type", type}});
}

int GltfFixture::integers(const std::vector<int>& v, int component_type, const std::string& type, bool normalized, bool pad) {
  const size_t size = component_type <= 5121 ? 1 : component_type <= 5123 ? 2 : 4;
  const size_t n = size_t(components(type)), element = n * size, stride = pad ? (element + 3) / 4 * 4 : element;
  const size_t count = v.size() / n;
  std::vector<unsigned char> bytes(count * stride, 0);
  for (size_t i = 0; i < count; ++i)
    for (size_t c = 0; c < n; ++c) {
      const int x = v[i * n + c];
      std::memcpy(&bytes[i * stride + c * size], &x, size);  // little-endian: the low bytes
    }
  const int bv = view(bytes.data(), bytes.size(), stride != element ? int(stride) : 0);
  nlohmann::json a = {{"bufferView", bv}, {"componentType", component_type}, {"count", count}, {"type", type}};
  if (normalized) a["normalized"] = true;
  return accessor(a);
}

int GltfFixture::quad_mesh(nlohmann::json attributes, int material) {
  attributes["POSITION"] = floats({-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0}, "VEC3");
  if (!attributes.contains("NORMAL")) attributes["NORMAL"] = floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int indices = integers({0, 3, 2, 0, 2, 1}, 5123, "SCALAR", false, false);
  nlohmann::json prim = {{"attributes", attributes}, {"indices", indices}};
  if (material >= 0) prim["material"] = material;
  j["meshes"].push_back({{"primitives", {prim}}});
  return int(j["meshes"].size() - 1);
}

int GltfFixture::texture(const std::string& uri) {
  if (!j.contains("samplers")) j["samplers"] = {{{"wrapS", 10497}, {"wrapT", 10497}, {"magFilter", 9729}}};
  j["images"].push_back({{"uri", uri}});
  j["textures"].push_back({{"source", j["images"].size() - 1}, {"sampler", 0}});
  return int(j["textures"].size() - 1);
}

std::string GltfFixture::text() const {
  nlohmann::json doc = j;
  doc["buffers"] = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
  return doc.dump(1);
}

}  // namespace lancer::test
