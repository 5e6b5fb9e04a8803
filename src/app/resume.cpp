// --resume: partial renders go on, finished ones take more samples, the scene and settings must match.
#include "app/resume.h"

#include "lancer/core/error.h"
#include "lancer/io/image_reader.h"
#include "lancer/scene/render_settings.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>

namespace lancer::app {
namespace {

std::string as_text(const MetadataValue& v) {
  if (const int* i = std::get_if<int>(&v)) return std::to_string(*i);
  if (const float* f = std::get_if<float>(&v)) return fmt::format("{}", *f);
  return std::get<std::string>(v);
}

std::string stored(const Image& img, const std::string& key) {
  const auto it = img.metadata.find(key);
  if (it != img.metadata.end()) return it->second;
  // keys added after files were written: such a file was rendered with the key's old behaviour
  if (key == "lancer:split_depth") return std::to_string(split_at_every_depth);
  return "(absent)";
}

/// The same value, written by this build and read back (numbers as numbers: "0.5" = "0.500000").
bool same_value(const MetadataValue& v, const std::string& text) {
  if (std::holds_alternative<std::string>(v)) return std::get<std::string>(v) == text;
  char* end = nullptr;
  const double read = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return false;
  if (const int* i = std::get_if<int>(&v)) return read == double(*i);
  return float(read) == std::get<float>(v);
}

}  // namespace

// the scene by canonical path and content hash; every setting that changes a sample's value
const char* const render_identity_keys[] = {
    "lancer:scene_path", "lancer:scene_hash", "lancer:scene_options", "lancer:overrides", "lancer:camera",
    "lancer:environment",
    "lancer:seed", "lancer:max_depth", "lancer:split_depth", "lancer:sampler", "lancer:filter", "lancer:filter_radius",
    "lancer:light_samples", "lancer:light_sampling", "lancer:glossy_samples", "lancer:integrator",
    "lancer:ray_epsilon", "lancer:width", "lancer:height", "lancer:shutter", "lancer:crop", "lancer:variance", "lancer:aov",
    nullptr};

ResumePlan plan_resume(const std::string& path, const ImageMetadata& metadata, int spp, bool prefix_stable) {
  ResumePlan plan;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return plan;
  const Image earlier = read_image(path);
  for (const char* const* key = render_identity_keys; *key; ++key) {
    for (const auto& [k, v] : metadata) {
      if (k == *key && !same_value(v, stored(earlier, k))) {
        throw UsageError(fmt::format("--resume: {} has {} = {}, this render {} (render it without --resume, or to another file)",
                                     path, k, stored(earlier, k), as_text(v)));
      }
    }
  }
  const bool partial = stored(earlier, "lancer:partial") == "1";
  const int pattern_spp = std::atoi(stored(earlier, "lancer:spp").c_str());
  const int done = partial ? std::atoi(stored(earlier, "lancer:spp_done").c_str()) : pattern_spp;
  if (done <= 0) throw UsageError(fmt::format("--resume: {} has no lancer:spp / lancer:spp_done", path));
  if (!partial && done == spp) {
    plan.action = ResumePlan::Action::Done;
    plan.message = fmt::format("{} is complete ({} spp): nothing to resume", path, done);
    return plan;
  }
  if (done >= spp) {
    plan.action = ResumePlan::Action::Done;
    plan.message = fmt::format("{} already holds {} spp, at least --spp {}: left as it is", path, done, spp);
    return plan;
  }
  if (!prefix_stable && pattern_spp != spp) {
    plan.message = fmt::format("{}: starting over: the {} sampler lays its pattern for the whole spp, so the {} spp "
                               "laid for {} are not the first samples of a {} spp render (--sampler sobol or "
                               "independent renders go on instead)",
                               path, stored(earlier, "lancer:sampler"), done, pattern_spp, spp);
    return plan;
  }
  if (!Film::from_state(earlier, plan.film)) {
    throw UsageError(fmt::format("--resume: {} holds no render state (state.* channels); render it without --resume", path));
  }
  plan.action = ResumePlan::Action::Continue;
  plan.spp_done = done;
  plan.message = fmt::format("resuming {} at {} of {} spp", path, done, spp);
  return plan;
}

}  // namespace lancer::app
