// Names of the samplers, filters and light-sampling strategies a scene or the command line may ask for.
#include "lancer/scene/render_settings.h"

namespace lancer {

bool parse_sampler_kind(const std::string& name, SamplerKind& kind) {
  if (name == "regular") kind = SamplerKind::Regular;
  else if (name == "stratified") kind = SamplerKind::Stratified;
  else if (name == "independent") kind = SamplerKind::Independent;
  else if (name == "sobol") kind = SamplerKind::Sobol;
  else if (name == "zsobol") kind = SamplerKind::ZSobol;
  else return false;
  return true;
}

const char* sampler_name(SamplerKind kind) {
  switch (kind) {
    case SamplerKind::Regular: return "regular";
    case SamplerKind::Independent: return "independent";
    case SamplerKind::Sobol: return "sobol";
    case SamplerKind::ZSobol: return "zsobol";
    default: return "stratified";
  }
}

bool parse_filter_kind(const std::string& name, FilterKind& kind) {
  if (name == "box") kind = FilterKind::Box;
  else if (name == "tent") kind = FilterKind::Tent;
  else if (name == "gaussian") kind = FilterKind::Gaussian;
  else if (name == "mitchell") kind = FilterKind::Mitchell;
  else return false;
  return true;
}

const char* filter_name(FilterKind kind) {
  switch (kind) {
    case FilterKind::Tent: return "tent";
    case FilterKind::Gaussian: return "gaussian";
    case FilterKind::Mitchell: return "mitchell";
    default: return "box";
  }
}

}  // namespace lancer
