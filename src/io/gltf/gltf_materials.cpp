// glTF materials and textures to lancer's Pbr material (field by field in docs/gltf.md).
#include "io/gltf/gltf_context.h"
#include "io/gltf/gltf_images.h"
#include "io/gltf/gltf_texture_transform.h"
#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace lancer::gltf {
namespace {

WrapMode wrap_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return WrapMode::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return WrapMode::MirroredRepeat;
    default: return WrapMode::Repeat;
  }
}

const tinygltf::Value* ext(const tinygltf::ExtensionMap& map, const char* name) {
  const auto it = map.find(name);
  return it == map.end() ? nullptr : &it->second;
}

int ext_texture_index(const tinygltf::Value& obj, const char* key) {
  if (!obj.Has(key)) return -1;
  const tinygltf::Value& t = obj.Get(key);
  return t.Has("index") && t.Get("index").IsNumber() ? t.Get("index").GetNumberAsInt() : -1;
}

}  // namespace

std::string where(const Context& c, const char* array, int index, const std::string& name) {
  return name.empty() ? fmt::format("{}: {}[{}]", c.file, array, index) : fmt::format("{}: {}[{}] \"{}\"", c.file, array, index, name);
}

double ext_number(const tinygltf::Value& obj, const char* key, double fallback) {
  if (!obj.IsObject() || !obj.Has(key)) return fallback;
  const tinygltf::Value& v = obj.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

int32_t texture_for(Context& c, int gltf_texture, bool srgb, const std::string& used_by) {
  if (gltf_texture < 0) return -1;
  const auto key = std::make_pair(gltf_texture, srgb);
  if (auto it = c.textures.find(key); it != c.textures.end()) return it->second;
  if (size_t(gltf_texture) >= c.model.textures.size()) {
    throw SceneError(fmt::format("{}: {}: texture {} does not exist", c.file, used_by, gltf_texture));
  }
  const tinygltf::Texture& tex = c.model.textures[size_t(gltf_texture)];
  if (tex.source < 0 || size_t(tex.source) >= c.model.images.size()) {
    throw SceneError(fmt::format("{}: names image {}, which does not exist", where(c, "textures", gltf_texture, tex.name), tex.source));
  }
  const tinygltf::Image& image = c.model.images[size_t(tex.source)];
  Texture t = decode_image(image, srgb, where(c, "images", tex.source, image.name));
  if (tex.sampler >= 0 && size_t(tex.sampler) < c.model.samplers.size()) {
    const tinygltf::Sampler& s = c.model.samplers[size_t(tex.sampler)];
    t.wrap_u = wrap_mode(s.wrapS);
    t.wrap_v = wrap_mode(s.wrapT);
    t.nearest = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
  }
  const int32_t id = int32_t(c.scene.textures.size());
  c.scene.textures.push_back(std::move(t));
  c.textures[key] = id;
  return id;
}

uint32_t material_for(Context& c, int index) {
  if (auto it = c.materials.find(index); it != c.materials.end()) return it->second;
  Material m;
  m.kind = MaterialKind::Pbr;
  m.back_face = BackFace::Cull;
  if (index >= 0) {
    if (size_t(index) >= c.model.materials.size()) {
      throw SceneError(fmt::format("{}: material {} does not exist ({} materials)", c.file, index, c.model.materials.size()));
    }
    const tinygltf::Material& g = c.model.materials[size_t(index)];
    const std::string at = where(c, "materials", index, g.name).substr(c.file.size() + 2);
    m.name = g.name.empty() ? fmt::format("gltf material {}", index) : g.name;
    const auto& pbr = g.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) {
      m.albedo = Rgb(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]), float(pbr.baseColorFactor[2]));
      m.alpha = float(pbr.baseColorFactor[3]);
    } else {
      m.albedo = Rgb(1.0f);
    }
    // every texture slot: its uv set (any TEXCOORD_n; the material's first two are kept) and transform
    TextureRef base = texture_ref(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions);
    TextureRef mr = texture_ref(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                pbr.metallicRoughnessTexture.extensions);
    TextureRef normal = texture_ref(g.normalTexture.index, g.normalTexture.texCoord, g.normalTexture.extensions);
    TextureRef emissive = texture_ref(g.emissiveTexture.index, g.emissiveTexture.texCoord, g.emissiveTexture.extensions);
    TextureRef transmission;
    const tinygltf::Value* tx = ext(g.extensions, "KHR_materials_transmission");
    if (tx && tx->Has("transmissionTexture")) transmission = texture_ref(tx->Get("transmissionTexture"));
    if (g.emissiveFactor.size() == 3) {
      m.emission = Rgb(float(g.emissiveFactor[0]), float(g.emissiveFactor[1]), float(g.emissiveFactor[2]));
    }
    if (!m.emits()) emissive.texture = -1;  // a texture times black
    bool more_than_two = false;
    c.material_texcoords[index] = assign_uv_sets({&base, &mr, &normal, &emissive, &transmission}, more_than_two);
    if (more_than_two) {
      warn_once("gltf-texcoord", fmt::format("{}: {} reads more than two uv sets; lancer keeps the two lowest "
                                             "(the others read the first)", c.file, at));
    }
    m.albedo_texture = texture_for(c, base.texture, true, at + " baseColorTexture");
    m.albedo_uv = base.mapping;
    m.metallic = float(pbr.metallicFactor);
    m.roughness = float(pbr.roughnessFactor);
    m.metallic_roughness_texture = texture_for(c, mr.texture, false, at + " metallicRoughnessTexture");
    m.metallic_roughness_uv = mr.mapping;
    m.normal_texture = texture_for(c, normal.texture, false, at + " normalTexture");
    m.normal_uv = normal.mapping;
    m.normal_scale = float(g.normalTexture.scale);
    m.emission_texture = texture_for(c, emissive.texture, true, at + " emissiveTexture");
    m.emission_uv = emissive.mapping;
    m.transmission_texture = texture_for(c, transmission.texture, false, at + " transmissionTexture");
    m.transmission_uv = transmission.mapping;
    if (g.alphaMode == "MASK") m.alpha_mode = AlphaMode::Mask;
    else if (g.alphaMode == "BLEND") m.alpha_mode = AlphaMode::Blend;
    m.alpha_cutoff = float(g.alphaCutoff);
    m.back_face = g.doubleSided ? BackFace::Shade : BackFace::Cull;

    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_emissive_strength")) {
      m.emission *= float(ext_number(*e, "emissiveStrength", 1.0));
    }
    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_ior")) m.ior = float(ext_number(*e, "ior", 1.5));
    if (!(m.ior >= 1.0f)) throw SceneError(fmt::format("{}: KHR_materials_ior ior {} must be >= 1", where(c, "materials", index, g.name), m.ior));
    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_specular")) {
      m.specular_factor = float(ext_number(*e, "specularFactor", 1.0));
      if (e->Has("specularColorFactor") && e->Get("specularColorFactor").IsArray() && e->Get("specularColorFactor").ArrayLen() == 3) {
        const auto& a = e->Get("specularColorFactor");
        m.specular_color = Rgb(float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble()), float(a.Get(2).GetNumberAsDouble()));
      }
      if (ext_texture_index(*e, "specularTexture") >= 0 || ext_texture_index(*e, "specularColorTexture") >= 0) {
        warn_once("gltf-specular-texture", fmt::format("{}: KHR_materials_specular textures are not supported (factors used)", c.file));
      }
    }
    if (tx) m.transmission = float(ext_number(*tx, "transmissionFactor", 0.0));
    if (const tinygltf::Value* e = ext(g.extensions, "KHR_materials_volume")) {
      m.thin_walled = !(ext_number(*e, "thicknessFactor", 0.0) > 0.0);
      const double distance = ext_number(*e, "attenuationDistance", std::numeric_limits<double>::infinity());
      Rgb color(1.0f);
      if (e->Has("attenuationColor") && e->Get("attenuationColor").IsArray() && e->Get("attenuationColor").ArrayLen() == 3) {
        const auto& a = e->Get("attenuationColor");
        color = Rgb(float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble()), float(a.Get(2).GetNumberAsDouble()));
      }
      if (!m.thin_walled && std::isfinite(distance) && distance > 0.0) {
        for (int i = 0; i < 3; ++i) m.sigma_a[i] = float(-std::log(std::max(double(color[i]), 1e-12)) / distance);
      }
    }
  } else {
    m.name = "gltf default material";
    m.albedo = Rgb(1.0f);
    m.metallic = 1.0f;
    m.roughness = 1.0f;
  }
  const uint32_t id = uint32_t(c.scene.materials.size());
  c.scene.materials.push_back(m);
  c.materials[index] = id;
  return id;
}

}  // namespace lancer::gltf
