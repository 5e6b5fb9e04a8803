// The dielectrics a ray is inside, with priorities for nested and overlapping media (Schmidt &
// Budge, "Simple Nested Dielectrics in Ray Traced Images", JGT 2002): the medium a ray is in is
// the one of highest priority (the most recently entered among equals).
#pragma once

#include <cstdint>

namespace lancer {

class MediumStack {
 public:
  static constexpr int capacity = 6;
  static constexpr uint32_t none = ~0u;

  bool empty() const { return m_size == 0; }

  /// The medium the ray travels in: highest priority, latest entered among equals.
  uint32_t top() const {
    int best = -1;
    for (int i = 0; i < m_size; ++i)
      if (best < 0 || m_priority[i] >= m_priority[best]) best = i;
    return best < 0 ? none : m_ids[best];
  }
  bool contains(uint32_t id) const {
    for (int i = 0; i < m_size; ++i)
      if (m_ids[i] == id) return true;
    return false;
  }

  /// Enters material id; false when the stack is full (the entry is then not recorded).
  bool push(uint32_t id, int priority = 0) {
    if (m_size == capacity) return false;
    m_ids[m_size] = id;
    m_priority[m_size] = priority;
    ++m_size;
    return true;
  }

  /// Leaves material id (the innermost entry of that id); no-op when not inside it.
  void remove(uint32_t id) {
    for (int i = m_size - 1; i >= 0; --i) {
      if (m_ids[i] != id) continue;
      for (int j = i; j + 1 < m_size; ++j) m_ids[j] = m_ids[j + 1], m_priority[j] = m_priority[j + 1];
      --m_size;
      return;
    }
  }

 private:
  uint32_t m_ids[capacity] = {};
  int m_priority[capacity] = {};
  int m_size = 0;
};

}  // namespace lancer
