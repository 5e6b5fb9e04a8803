// Texture lookups: checker parity, or bilinear image filtering with per-axis wrap modes.
#include "lancer/texture/texture.h"

#include <algorithm>
#include <cmath>

namespace lancer {
namespace {

int wrap(int i, int n, WrapMode mode) {
  switch (mode) {
    case WrapMode::ClampToEdge: return std::clamp(i, 0, n - 1);
    case WrapMode::MirroredRepeat: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
    default: {
      int m = i % n;
      return m < 0 ? m + n : m;
    }
  }
}

Vec4 image_lookup(const Texture& t, const Vec2& uv) {
  const float fx = uv.x * float(t.width) - 0.5f, fy = uv.y * float(t.height) - 0.5f;
  if (!std::isfinite(fx) || !std::isfinite(fy)) return t.texels[0];
  if (t.nearest) {
    const int x = wrap(int(std::floor(fx + 0.5f)), t.width, t.wrap_u), y = wrap(int(std::floor(fy + 0.5f)), t.height, t.wrap_v);
    return t.texels[size_t(y) * t.width + x];
  }
  const float x0f = std::floor(fx), y0f = std::floor(fy);
  const float ax = fx - x0f, ay = fy - y0f;
  const int x0 = int(x0f), y0 = int(y0f);
  const int xa = wrap(x0, t.width, t.wrap_u), xb = wrap(x0 + 1, t.width, t.wrap_u);
  const int ya = wrap(y0, t.height, t.wrap_v), yb = wrap(y0 + 1, t.height, t.wrap_v);
  const Vec4& c00 = t.texels[size_t(ya) * t.width + xa];
  const Vec4& c10 = t.texels[size_t(ya) * t.width + xb];
  const Vec4& c01 = t.texels[size_t(yb) * t.width + xa];
  const Vec4& c11 = t.texels[size_t(yb) * t.width + xb];
  return (1.0f - ay) * ((1.0f - ax) * c00 + ax * c10) + ay * ((1.0f - ax) * c01 + ax * c11);
}

}  // namespace

Vec4 eval_texture(const Texture& t, const Vec2& uv) {
  if (t.kind == TextureKind::Image) return image_lookup(t, uv);
  const int parity = int(std::floor(uv.x * t.scale)) + int(std::floor(uv.y * t.scale));
  return (parity & 1) ? t.odd : t.even;
}

}  // namespace lancer
