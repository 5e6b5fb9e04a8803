// The dielectrics a ray is inside, innermost last: gives the IOR on both sides of an interface.
#pragma once

#include <cstdint>

namespace lancer {

class MediumStack {
 public:
  static constexpr int capacity = 6;
  static constexpr uint32_t none = ~0u;

  bool empty() const { return m_size == 0; }
  uint32_t top() const { return m_size ? m_ids[m_size - 1] : none; }

  /// Enters material id; false when the stack is full (the entry is then not recorded).
  bool push(uint32_t id) {
    if (m_size == capacity) return false;
    m_ids[m_size++] = id;
    return true;
  }

  /// Leaves material id (the innermost entry of that id); no-op when not inside it.
  void remove(uint32_t id) {
    for (int i = m_size - 1; i >= 0; --i) {
      if (m_ids[i] != id) continue;
      for (int j = i; j + 1 < m_size; ++j) m_ids[j] = m_ids[j + 1];
      --m_size;
      return;
    }
  }

 private:
  uint32_t m_ids[capacity] = {};
  int m_size = 0;
};

}  // namespace lancer
