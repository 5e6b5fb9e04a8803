// How each output file is written, from the command line: --half (EXR), --bits 16 (display
// formats that hold it), --alpha (formats with an alpha channel).
#pragma once

#include "app/render_args.h"
#include "lancer/io/image_writer.h"

#include <string>
#include <vector>

namespace lancer::app {

/// Checks --half and --bits against the outputs before anything is rendered (UsageError naming
/// the file); warns about outputs that cannot hold the alpha --alpha asks for.
void check_output_options(const RenderArgs& a, const std::vector<std::string>& outputs);

/// How path is written for image (the film's channels): the extension's defaults, then --half,
/// --bits and the alpha channel.
OutputFormat output_format(const RenderArgs& a, const std::string& path, const Image& image);

}  // namespace lancer::app
