// Private to src/io/gltf: node animations (translation, rotation, scale and morph-weight
// channels; LINEAR, STEP and CUBICSPLINE samplers) evaluated at a time, for motion blur over the shutter.
#pragma once

#include "lancer/core/math.h"

#include <tiny_gltf.h>

#include <map>
#include <string>
#include <vector>

namespace lancer::gltf {

struct Track {
  std::vector<float> times;
  std::vector<float> values;  // components per key (x3 for CUBICSPLINE: in-tangent, value, out-tangent)
  int components = 0;
  std::string interpolation = "LINEAR";
};

struct NodeAnimation {
  Track translation, rotation, scale;
  Track weights;  // morph target weights of the node's mesh (components = its target count)
  bool moves_node() const { return !translation.times.empty() || !rotation.times.empty() || !scale.times.empty(); }
};

/// Every animation's channels by target node (a later animation's channel replaces an earlier one).
std::map<int, NodeAnimation> read_animations(const tinygltf::Model& model, const std::string& file);

/// A track's value at `time` (seconds), clamped to its first and last keys.
std::vector<double> sample_track(const Track& track, double time);

/// The node's local transform at `time` (seconds), animated paths replacing its static TRS.
DMat4 animated_local(const tinygltf::Node& node, const NodeAnimation& anim, double time);

}  // namespace lancer::gltf
