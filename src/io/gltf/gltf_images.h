// Private to src/io/gltf: glTF images kept encoded by tinygltf, then decoded through the OpenImageIO module.
#pragma once

#include "lancer/texture/texture.h"

#include <tiny_gltf.h>

#include <string>

namespace lancer::gltf {

/// tinygltf image callback: keeps the encoded bytes (image->as_is) for decode_image.
bool keep_encoded_image(tinygltf::Image* image, int index, std::string* err, std::string* warn, int req_width,
                        int req_height, const unsigned char* bytes, int size, void* user);

/// Decodes an image kept by keep_encoded_image into linear RGBA texels (sRGB-decoded when srgb);
/// `where` names the image in errors.
Texture decode_image(const tinygltf::Image& image, bool srgb, const std::string& where);

}  // namespace lancer::gltf
