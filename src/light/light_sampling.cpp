#include "lancer/light/light_sampling.h"

#include <cmath>

namespace lancer {

bool parse_light_sampling(const std::string& name, LightSampling& s) {
  if (name == "area") s = LightSampling::Area;
  else if (name == "solid-angle") s = LightSampling::SolidAngle;
  else if (name == "auto") s = LightSampling::Auto;
  else return false;
  return true;
}

const char* light_sampling_name(LightSampling s) {
  switch (s) {
    case LightSampling::Area: return "area";
    case LightSampling::Auto: return "auto";
    default: return "solid-angle";
  }
}

}  // namespace lancer
