// Rigid motion keys: interpolation and matrices.
#include "lancer/scene/shape.h"

#include <algorithm>

namespace lancer {

TransformKey interpolate_keys(const std::vector<TransformKey>& keys, double time) {
  if (keys.empty()) return {};
  if (time <= keys.front().time) return keys.front();
  if (time >= keys.back().time) return keys.back();
  const auto it = std::upper_bound(keys.begin(), keys.end(), time, [](double t, const TransformKey& k) { return t < k.time; });
  const TransformKey& b = *it;
  const TransformKey& a = *(it - 1);
  const double f = (time - a.time) / (b.time - a.time);
  TransformKey k;
  k.time = time;
  k.translation = glm::mix(a.translation, b.translation, f);
  k.scale = glm::mix(a.scale, b.scale, f);
  k.rotation = glm::slerp(a.rotation, b.rotation, f);
  return k;
}

DMat4 key_matrix(const TransformKey& k) {
  DMat4 m(1.0);
  m[3] = glm::dvec4(k.translation, 1.0);
  const DMat4 r = glm::mat4_cast(glm::normalize(k.rotation));
  DMat4 s(1.0);
  s[0][0] = k.scale.x;
  s[1][1] = k.scale.y;
  s[2][2] = k.scale.z;
  return m * r * s;
}

}  // namespace lancer
