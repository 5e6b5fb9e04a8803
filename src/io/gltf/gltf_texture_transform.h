// Private to src/io/gltf: which uv set each texture slot reads (texCoord, any index) and its
// KHR_texture_transform.
#pragma once

#include "lancer/scene/material.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace lancer::gltf {

/// A texture reference as a material slot sees it: the glTF texture, the TEXCOORD_n it reads
/// (the transform's texCoord override applied) and the transform as an affine uv map.
struct TextureRef {
  int texture = -1;
  int texcoord = 0;
  UvMapping mapping;  // set still 0: assign_uv_sets chooses it
};

/// From a core textureInfo (baseColorTexture, normalTexture, ...): index, texCoord, extensions.
TextureRef texture_ref(int index, int texcoord, const tinygltf::ExtensionMap& extensions);
/// From a textureInfo inside an extension (raw JSON: {"index", "texCoord", "extensions"}).
TextureRef texture_ref(const tinygltf::Value& info);

/// KHR_texture_transform as uv' = T(offset) R(rotation) S(scale) uv (the extension's matrix).
UvMapping texture_transform(const tinygltf::Value& transform);

/// The TEXCOORD_n a material's slots read, lowest first, at most two (the mesh's uvs and uvs1);
/// sets each slot's mapping.set. More than two sets: the extra ones read the first, and
/// more_than_two is set.
std::vector<int> assign_uv_sets(std::vector<TextureRef*> slots, bool& more_than_two);

}  // namespace lancer::gltf
