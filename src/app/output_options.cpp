// Output formats from the command line.
#include "app/output_options.h"

#include "lancer/core/error.h"

#include <fmt/format.h>

#include <algorithm>

namespace lancer::app {

void check_output_options(const RenderArgs& a, const std::vector<std::string>& outputs) {
  if (a.bits != 8 && a.bits != 16) throw UsageError(fmt::format("--bits {}: expected 8 or 16", a.bits));
  bool exr = false;
  for (const auto& out : outputs) {
    const FormatTraits t = format_traits(out);
    exr = exr || t.kind == ImageKind::Exr;
    if (a.bits == 16 && !t.linear && !t.bits16) {
      throw UsageError(fmt::format("{}: the {} format holds 8 bits per channel; --bits 16 is for .png, .ppm, .sgi, "
                                   ".dpx, .iff and .rla",
                                   out, t.name));
    }
    if (a.alpha && !t.alpha) {
      if (a.verbosity != Verbosity::Quiet)
        fmt::print(stderr, "warning: {}: the {} format has no alpha channel; --alpha goes to the other outputs\n", out, t.name);
    }
  }
  if (a.half && !exr) throw UsageError("--half writes half-float EXR: give an .exr output");
}

OutputFormat output_format(const RenderArgs& a, const std::string& path, const Image& image) {
  OutputFormat f = output_format_for(path, image, a.exposure);
  const FormatTraits t = format_traits(path);
  if (t.kind == ImageKind::Exr) {
    if (a.half) {
      // colour and AOVs in half; the render state stays float, so --resume stays exact
      for (const auto& name : f.channels) f.channel_types.push_back(name.rfind("state.", 0) == 0 ? PixelType::Float : PixelType::Half);
    }
    return f;
  }
  if (a.bits == 16 && !t.linear) f.pixel_type = PixelType::UInt16;
  const bool has_alpha = std::find(image.channels.begin(), image.channels.end(), "A") != image.channels.end();
  if (has_alpha && t.alpha && f.channels.size() == 3) {
    f.channels.push_back("A");
    f.alpha_channel = 3;
  }
  return f;
}

}  // namespace lancer::app
