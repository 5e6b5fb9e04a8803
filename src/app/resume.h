// --resume: what to do with the EXR output of an earlier render of the same scene and settings.
#pragma once

#include "lancer/io/image_writer.h"
#include "lancer/render/film.h"

#include <string>

namespace lancer::app {

/// Metadata keys that must be equal for a render to go on from an earlier one's samples.
extern const char* const render_identity_keys[];

struct ResumePlan {
  enum class Action {
    Fresh,     // no earlier samples to use: render from the start
    Continue,  // film holds the first spp_done samples of this render
    Done,      // the file already holds the samples asked for: leave it
  };
  Action action = Action::Fresh;
  Film film;
  int spp_done = 0;
  std::string message;  // what was decided and why, for stderr (empty when nothing to say)
};

/// Reads the EXR at path (absent: Fresh) and decides for a render with `metadata` and target
/// `spp`. Samples of an earlier render are a prefix of this one when its settings match (else
/// UsageError naming the key) and its sampler does not depend on spp, or was laid for the same
/// spp (`prefix_stable` false: stratified and regular lay their pattern over the whole spp, so
/// a render continued to more samples starts over).
ResumePlan plan_resume(const std::string& path, const ImageMetadata& metadata, int spp, bool prefix_stable);

}  // namespace lancer::app
