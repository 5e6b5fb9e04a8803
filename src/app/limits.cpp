// Resource limits.
#include "app/limits.h"

#include "lancer/core/error.h"
#include "lancer/render/aov.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

namespace lancer::app {

uint64_t physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? uint64_t(pages) * uint64_t(page) : (uint64_t(16) << 30);
}

void check_render_limits(const Scene& scene, bool track_variance, uint8_t aovs) {
  const RenderSettings& rs = scene.render;
  const uint64_t pixels = uint64_t(rs.width) * uint64_t(rs.height);
  // the sampler indexes sample x sub-sample in 32 bits
  const uint64_t per_pixel = uint64_t(rs.spp) * uint64_t(std::max({1, rs.light_samples, rs.glossy_samples}));
  if (per_pixel > 0xffffffffULL) {
    throw UsageError(fmt::format("{} spp x {} light or glossy samples is more than 2^32 samples per pixel", rs.spp,
                                 std::max(rs.light_samples, rs.glossy_samples)));
  }
  if (pixels * uint64_t(rs.spp) > (uint64_t(1) << 50)) {
    throw UsageError(fmt::format("{}x{} at {} spp is {:.3g} samples: more than lancer counts (2^50)", rs.width, rs.height,
                                 rs.spp, double(pixels) * rs.spp));
  }
  // film: weighted RGB sums and weights (x2: the copy that undoes an abandoned pass), plus the variance sums
  // and the AOV sums (doubles: the weight, 3 per colour or vector, 1 for coverage and depth; x2 too)
  const int aov_doubles = aovs == 0 ? 0
                                    : 1 + ((aovs & aov::albedo) ? 3 : 0) + ((aovs & aov::normal) ? 3 : 0) +
                                          ((aovs & (aov::depth | aov::position | aov::alpha)) ? 1 : 0) +
                                          ((aovs & aov::depth) ? 1 : 0) + ((aovs & aov::position) ? 3 : 0);
  const uint64_t film = pixels * (16 + 16 + (track_variance ? 52 : 0) + 16 * uint64_t(aov_doubles));
  // geometry: vertices, indices and Embree's BVH, about 200 bytes per triangle
  const SceneSummary s = scene.summary();
  const uint64_t geometry = uint64_t(s.unique_triangles) * 200;
  const uint64_t need = film + geometry, have = physical_memory();
  if (need > have) {
    throw UsageError(fmt::format("this render needs about {:.1f} GiB ({}x{} film: {:.1f} GiB, {} triangles: {:.1f} GiB), "
                                 "more than this machine's {:.1f} GiB", double(need) / (1 << 30), rs.width, rs.height,
                                 double(film) / (1 << 30), s.unique_triangles, double(geometry) / (1 << 30),
                                 double(have) / (1 << 30)));
  }
}

}  // namespace lancer::app
