// Bad glTF input: each case exits with code 2, names the file and the offending object, and
// writes no image.
#include "support/gltf_fixture.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

namespace lancer {
namespace {

using test::GltfFixture;

GltfFixture one_triangle(std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0}) {
  GltfFixture f;
  f.triangle_mesh(xyz);
  f.root({{"mesh", 0}});
  return f;
}

/// The same document as a .glb (JSON chunk + BIN chunk).
std::string glb_of(const GltfFixture& f) {
  nlohmann::json doc = f.j;
  doc["buffers"] = {{{"byteLength", f.bin.size()}}};
  std::string json = doc.dump();
  while (json.size() % 4) json += ' ';
  std::vector<unsigned char> bin = f.bin;
  while (bin.size() % 4) bin.push_back(0);
  std::string out;
  auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(0x46546C67);
  u32(2);
  u32(uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  u32(uint32_t(json.size()));
  u32(0x4E4F534A);
  out += json;
  u32(uint32_t(bin.size()));
  u32(0x004E4942);
  out.append(bin.begin(), bin.end());
  return out;
}

struct Case {
  std::string name;
  std::string file_name;
  std::string content;
  std::string expected;
};

TEST(GltfErrors, BadFilesExitWith2AndNameTheObject) {
  const std::string dir = test::temp_dir("gltf-errors");
  std::vector<Case> cases;

  const std::string good_glb = glb_of(one_triangle());
  cases.push_back({"truncated", "truncated.glb", good_glb.substr(0, good_glb.size() / 2), "truncated.glb: cannot load glTF"});
  cases.push_back({"syntax", "syntax.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [}", "syntax.gltf: cannot load glTF"});
  {
    GltfFixture f = one_triangle();
    f.j["accessors"][0]["count"] = 1000;  // reads past the buffer view
    cases.push_back({"accessor_range", "range.gltf", f.text(), "range.gltf: accessors[0]: reads 12000 bytes, past the end of bufferViews[0]"});
  }
  {
    nlohmann::json doc = one_triangle().j;
    doc["buffers"] = {{{"byteLength", 36}, {"uri", "missing.bin"}}};
    cases.push_back({"missing_bin", "nobin.gltf", doc.dump(), "nobin.gltf: cannot load glTF"});
  }
  {
    GltfFixture f = one_triangle();
    f.j["images"] = {{{"uri", "missing.png"}}};
    f.j["textures"] = {{{"source", 0}}};
    f.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    f.j["meshes"][0]["primitives"][0]["material"] = 0;
    cases.push_back({"missing_texture", "notex.gltf", f.text(), "notex.gltf: images[0]: no image data (cannot read \"missing.png\")"});
  }
  {
    GltfFixture f;
    const uint16_t idx[] = {0, 1, 7};
    const int v = f.view(idx, sizeof idx);
    const int ia = f.accessor({{"bufferView", v}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
    f.triangle_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, ia);
    f.root({{"mesh", 0}});
    cases.push_back({"index_past", "index.gltf", f.text(), "index.gltf: meshes[0], primitive 0: index 7 (element 2 of accessors[0]) is past the vertex count 3"});
  }
  {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    cases.push_back({"nan", "nan.gltf", one_triangle({0, 0, 0, nan, 0, 0, 0, 1, 0}).text(), "nan.gltf: accessors[0]: element 1 is not a finite number"});
  }
  for (const Case& c : cases) {
    const std::string path = dir + "/" + c.file_name, out = dir + "/" + c.name + ".exr";
    std::ofstream(path, std::ios::binary) << c.content;
    const auto r = test::run_lancer("render " + path + " -o " + out);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << ": " << r.output;
    EXPECT_FALSE(test::file_exists(out)) << c.name;
  }
  // and the good .glb renders
  std::ofstream(dir + "/good.glb", std::ios::binary) << good_glb;
  EXPECT_EQ(test::run_lancer("render " + dir + "/good.glb --width 8 --height 8 -o " + dir + "/good.exr").exit_code, 0);
}

}  // namespace
}  // namespace lancer
