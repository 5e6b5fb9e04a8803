// Private to src/io/gltf: decoding glTF accessors (any component type, byte stride, normalised
// integers, sparse substitution) with bounds checks that name the accessor.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace lancer::gltf {

/// Components per element for an accessor type (SCALAR 1 ... MAT4 16).
int component_count(int type);

/// Components per element of accessor `accessor` (checked to exist).
int accessor_components(const tinygltf::Model& model, int accessor, const std::string& file);

/// The accessor's elements as floats (normalised integers mapped to [0, 1] or [-1, 1]), count x
/// components values; fails with SceneError "file: accessors[i] ...: why". `normalize_integers`
/// reads integer components as normalised even when the accessor does not say so (COLOR_n and
/// WEIGHTS_n, which the spec allows only as normalised integers).
std::vector<float> read_floats(const tinygltf::Model& model, int accessor, int expected_components, const std::string& file,
                               bool normalize_integers = false);

/// Index data (unsigned byte, short or int scalars).
std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor, const std::string& file);

}  // namespace lancer::gltf
