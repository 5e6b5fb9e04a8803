// The command line's changes to a loaded scene: image size (aspect kept, --scale), camera pose
// and field of view, render settings; each checked with a message naming the option.
#pragma once

#include "app/render_args.h"
#include "lancer/scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace lancer::app {

/// The glTF options the command line asks for (--scene, --camera, --no-default-lights, shutter).
GltfOptions gltf_options_for(const RenderArgs& a, const std::vector<double>& shutter, std::optional<double> frame_time);

/// Checks the glTF-only choices against a native scene (one camera, no scenes list).
void check_native_scene_choices(const RenderArgs& a, const std::string& scene_file);

/// Applies the overrides to scene (before commit): size, spp, depth, seed, shutter, camera,
/// sampler, filter, light and glossy samples. Throws UsageError.
void apply_render_overrides(Scene& scene, const RenderArgs& a, const std::vector<double>& shutter,
                            std::optional<double> frame_time);

/// --env PATH or --env R,G,B (or one grey number), with --env-scale and --env-rotate, over the
/// scene's own environment. Throws UsageError (or SceneError for an unreadable image).
void apply_environment(const RenderArgs& a, Scene& scene);

/// The environment as text (render metadata: a resumed render must be lit the same).
std::string environment_text(const Environment& e);

/// The camera's pose and lens as text (render metadata: a resumed render must use the same).
std::string camera_text(const Camera& c);

}  // namespace lancer::app
