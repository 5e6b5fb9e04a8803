#include "lancer/light/light_sampling.h"

namespace lancer {

bool parse_light_sampling(const std::string& name, LightSampling& s) {
  if (name == "area") s = LightSampling::Area;
  else if (name == "solid-angle") s = LightSampling::SolidAngle;
  else return false;
  return true;
}

const char* light_sampling_name(LightSampling s) { return s == LightSampling::Area ? "area" : "solid-angle"; }

}  // namespace lancer
