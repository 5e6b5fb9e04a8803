// Batched ray queries: the queue's rays in consecutive packets of 16 (the last one partial).
#include "lancer/render/ray_queue.h"

#include <algorithm>

namespace lancer {

void HitQueue::trace(const EmbreeAccel& accel, bool coherent) {
  const size_t n = rays.size();
  hits.resize(n);
  hit.resize(n);
  bool packet_hit[16];
  for (size_t i = 0; i < n; i += 16) {
    const int m = int(std::min<size_t>(16, n - i));
    accel.intersect16(rays.data() + i, m, hits.data() + i, packet_hit, coherent);
    for (int k = 0; k < m; ++k) hit[i + size_t(k)] = packet_hit[k];
  }
}

void ShadowQueue::trace(const EmbreeAccel& accel) {
  const size_t n = rays.size();
  blocked.resize(n);
  bool packet_blocked[16];
  for (size_t i = 0; i < n; i += 16) {
    const int m = int(std::min<size_t>(16, n - i));
    accel.occluded16(rays.data() + i, m, packet_blocked);
    for (int k = 0; k < m; ++k) blocked[i + size_t(k)] = packet_blocked[k];
  }
}

}  // namespace lancer
