// One frame of `lancer render`: load, override, render in passes, write, report.
#pragma once

#include "app/render_args.h"

#include <optional>
#include <string>
#include <vector>

namespace lancer::app {

/// Renders one frame (at frame_time for animations) to outputs; returns the exit code (0, or
/// 128 + signal when stopped, or the comparison's 0/1 with --compare).
int render_frame(const RenderArgs& args, std::optional<double> frame_time, const std::vector<std::string>& outputs);

}  // namespace lancer::app
