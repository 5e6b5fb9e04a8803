// Native scene parsing: the Cornell scene, transforms, instancing, and error messages with paths.
#include "lancer/core/error.h"
#include "lancer/io/scene_json.h"

#include <gtest/gtest.h>

#include <string>

namespace lancer {
namespace {

std::string wrap(const std::string& body) {
  return R"({"format": "lancer-scene/1", "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]})" + body + "}";
}

std::string error_of(const std::string& text) {
  try {
    parse_scene_json(text, "test.json", ".");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneJson, DefaultSceneLoads) {
  const Scene s = default_scene();
  EXPECT_EQ(s.shapes.size(), 7u);
  EXPECT_EQ(s.spheres.size(), 2u);
  EXPECT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.materials.size(), 5u);
  EXPECT_EQ(s.render.width, 512);
  EXPECT_EQ(s.render.max_depth, 8);
  EXPECT_FLOAT_EQ(s.materials[4].ior, 1.5f);
}

TEST(SceneJson, MaterialsShapesAndLightsAreRead) {
  const Scene s = parse_scene_json(wrap(R"(,
    "render": {"width": 64, "height": 32, "spp": 4, "max_depth": 3, "seed": 9, "background": 0.5},
    "materials": {"m": {"type": "diffuse", "albedo": [0.1, 0.2, 0.3], "specular": 0.5, "exponent": 20},
                  "g": {"type": "dielectric", "ior": 1.33, "absorption": {"color": [0.5, 1, 1], "distance": 2}}},
    "shapes": [{"type": "box", "min": [0, 0, 0], "max": [1, 1, 1], "material": "m",
                "transform": {"translate": [1, 2, 3], "scale": 2}},
               {"type": "sphere", "radius": 0.5, "material": "g"}],
    "lights": [{"type": "spot", "position": [0, 5, 0], "look_at": [0, 0, 0], "intensity": 10,
                "inner_angle": 10, "outer_angle": 20},
               {"type": "directional", "direction": [0, -1, 0], "irradiance": [1, 1, 1]}])"),
                                   "t.json", ".");
  EXPECT_EQ(s.render.width, 64);
  EXPECT_EQ(s.render.seed, 9u);
  EXPECT_FLOAT_EQ(s.render.background.g, 0.5f);
  auto material = [&](const std::string& name) {
    for (const Material& m : s.materials)
      if (m.name == name) return m;
    return Material{};
  };
  EXPECT_FLOAT_EQ(material("m").albedo.b, 0.3f);
  EXPECT_NEAR(material("g").sigma_a.r, std::log(2.0) / 2.0, 1e-6);
  EXPECT_EQ(material("g").sigma_a.g, 0.0f);
  EXPECT_EQ(s.meshes[0].triangle_count(), 12u);
  const DVec3 corner = DVec3(s.shapes[0].world_from_object * glm::dvec4(1, 1, 1, 1));
  EXPECT_DOUBLE_EQ(corner.x, 3.0);  // translate(1,2,3) * scale(2)
  EXPECT_DOUBLE_EQ(corner.z, 5.0);
  EXPECT_NEAR(s.lights[0].cos_outer, std::cos(20.0 * M_PI / 180.0), 1e-6);
  EXPECT_EQ(s.lights[1].kind, LightKind::Directional);
}

TEST(SceneJson, ErrorsNameTheJsonPath) {
  EXPECT_EQ(error_of(wrap(R"(, "materials": {"glass": {"type": "dielectric", "ior": -1.5}})")),
            "test.json: materials.glass.ior: must be > 0, got -1.5");
  EXPECT_EQ(error_of(wrap(R"(, "materials": {"w": {"type": "diffuse"}}, "shapes": [
                 {"type": "sphere", "material": "w"}, {"type": "sphere", "material": "glas"}])")),
            "test.json: shapes[1].material: unknown material \"glas\" (defined: w)");
  EXPECT_EQ(error_of(wrap(R"(, "materials": {"w": {"type": "diffuse", "albedo": [1, 2]}})")),
            "test.json: materials.w.albedo: expected an array of 3 numbers, got 2 elements");
  EXPECT_EQ(error_of(wrap(R"(, "render": {"width": 0})")),
            "test.json: render.width: 0 is out of range (expected 1 to 32768)");
  EXPECT_EQ(error_of(wrap(R"(, "render": {"spp": "many"})")), "test.json: render.spp: expected an integer, got a string");
  EXPECT_NE(error_of(wrap(R"(, "lights": [{"type": "point", "position": [0, 1, 0], "intensty": 3}])"))
                .find("test.json: lights[0].intensty: unknown key (expected one of: type, name, position, intensity)"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"camera": {}})"), "test.json: missing \"format\": \"lancer-scene/1\"");
  EXPECT_EQ(error_of(R"({"format": "lancer-scene/9"})"),
            "test.json: format: unsupported format \"lancer-scene/9\" (expected \"lancer-scene/1\")");
}

TEST(SceneJson, SyntaxErrorsGiveLineAndColumn) {
  const std::string e = error_of("{\n  \"format\": \"lancer-scene/1\",\n  \"camera\": {,}\n}");
  EXPECT_NE(e.find("test.json: JSON syntax error at line 3, column 14"), std::string::npos) << e;
}

TEST(SceneJson, MissingObjFileIsNamed) {
  const std::string e = error_of(wrap(R"(, "materials": {"w": {"type": "diffuse"}},
      "shapes": [{"type": "mesh", "file": "nothere.obj", "material": "w"}])"));
  EXPECT_NE(e.find("shapes[0].file: OBJ file \"nothere.obj\" not found"), std::string::npos) << e;
}

}  // namespace
}  // namespace lancer
