// Environments from files (any format OpenImageIO reads: EXR, HDR, PNG, ...), from a constant,
// and the built-in studio environment lancer lights glTF files with when they bring no light.
#pragma once

#include "lancer/scene/environment.h"

#include <string>

namespace lancer {

/// An equirectangular image; throws UsageError naming the file when it cannot be read, is too
/// small (at least 2 x 3 texels) or holds negative or non-finite radiance.
Environment load_environment_image(const std::string& path);

/// A constant environment of radiance L.
Environment constant_environment(const Rgb& radiance);

/// A neutral studio environment, made procedurally (no image file): a soft white overhead
/// area, a brighter key to one side, a grey horizon band and a darker floor (docs/gltf.md
/// shows it). Mean radiance about 0.5.
Environment studio_environment();

}  // namespace lancer
