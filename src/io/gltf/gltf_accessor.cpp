// glTF accessor decoding (glTF 2.0 spec 3.6 and 5.1).
#include "io/gltf/gltf_accessor.h"

#include "lancer/core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lancer::gltf {
namespace {

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

template <typename T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// One component as a float; normalised integers per spec 3.11 (signed: max(c / MAX, -1)).
float decode(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float v = float(load<int8_t>(p));
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const float v = float(load<uint16_t>(p));
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const float v = float(load<int16_t>(p));
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return float(load<uint32_t>(p));
    default: return 0.0f;
  }
}

uint32_t decode_index(const unsigned char* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<uint16_t>(p);
    default: return load<uint32_t>(p);
  }
}

/// The bytes of `count` elements of `element_size` at `offset` in buffer view `view`, with
/// `stride` (0 = packed); checks every byte lies inside the view and the buffer.
struct Span {
  const unsigned char* base = nullptr;
  size_t stride = 0;
};

Span view_span(const tinygltf::Model& model, int view_index, size_t offset, size_t count, size_t element_size,
               bool allow_stride, const std::string& where) {
  if (view_index < 0 || size_t(view_index) >= model.bufferViews.size()) {
    throw SceneError(fmt::format("{}: bufferView {} does not exist", where, view_index));
  }
  const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
    throw SceneError(fmt::format("{}: bufferViews[{}] names buffer {}, which does not exist", where, view_index, view.buffer));
  }
  const tinygltf::Buffer& buffer = model.buffers[size_t(view.buffer)];
  const size_t stride = allow_stride && view.byteStride ? view.byteStride : element_size;
  if (stride < element_size) {
    throw SceneError(fmt::format("{}: bufferViews[{}] byteStride {} is smaller than an element ({} bytes)", where,
                                 view_index, stride, element_size));
  }
  const size_t needed = count == 0 ? 0 : offset + (count - 1) * stride + element_size;
  if (needed > view.byteLength) {
    throw SceneError(fmt::format("{}: reads {} bytes, past the end of bufferViews[{}] ({} bytes)", where, needed,
                                 view_index, view.byteLength));
  }
  if (view.byteOffset + view.byteLength > buffer.data.size()) {
    throw SceneError(fmt::format("{}: bufferViews[{}] ends at byte {}, past the end of buffers[{}] ({} bytes)", where,
                                 view_index, view.byteOffset + view.byteLength, view.buffer, buffer.data.size()));
  }
  return {buffer.data.data() + view.byteOffset + offset, stride};
}

const tinygltf::Accessor& accessor_at(const tinygltf::Model& model, int index, const std::string& file) {
  if (index < 0 || size_t(index) >= model.accessors.size()) {
    throw SceneError(fmt::format("{}: accessor {} does not exist ({} accessors)", file, index, model.accessors.size()));
  }
  return model.accessors[size_t(index)];
}

std::string where_of(const tinygltf::Accessor& a, int index, const std::string& file) {
  return a.name.empty() ? fmt::format("{}: accessors[{}]", file, index)
                        : fmt::format("{}: accessors[{}] \"{}\"", file, index, a.name);
}

}  // namespace

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

int accessor_components(const tinygltf::Model& model, int index, const std::string& file) {
  return component_count(accessor_at(model, index, file).type);
}

std::vector<float> read_floats(const tinygltf::Model& model, int index, int expected_components, const std::string& file,
                               bool normalize_integers) {
  const tinygltf::Accessor& a = accessor_at(model, index, file);
  const bool normalized = a.normalized || (normalize_integers && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::string where = where_of(a, index, file);
  const int nc = component_count(a.type);
  const int cs = component_size(a.componentType);
  if (nc != expected_components) {
    throw SceneError(fmt::format("{}: has {} components per element, expected {}", where, nc, expected_components));
  }
  if (cs == 0) throw SceneError(fmt::format("{}: unknown componentType {}", where, a.componentType));
  std::vector<float> out(a.count * size_t(nc), 0.0f);
  const size_t element = size_t(nc) * size_t(cs);
  if (a.bufferView >= 0) {
    const Span s = view_span(model, a.bufferView, a.byteOffset, a.count, element, true, where);
    for (size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < nc; ++c) out[i * nc + c] = decode(s.base + i * s.stride + size_t(c) * cs, a.componentType, normalized);
  }
  if (a.sparse.isSparse) {
    const auto& sp = a.sparse;
    if (sp.count < 0 || size_t(sp.count) > a.count) throw SceneError(fmt::format("{}: sparse count {} is out of range", where, sp.count));
    const int ics = component_size(sp.indices.componentType);
    if (ics == 0 || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
      throw SceneError(fmt::format("{}: sparse indices need an unsigned integer componentType", where));
    }
    const Span is = view_span(model, sp.indices.bufferView, size_t(sp.indices.byteOffset), size_t(sp.count), size_t(ics), false, where + " sparse.indices");
    const Span vs = view_span(model, sp.values.bufferView, size_t(sp.values.byteOffset), size_t(sp.count), element, false, where + " sparse.values");
    for (int k = 0; k < sp.count; ++k) {
      const uint32_t target = decode_index(is.base + size_t(k) * ics, sp.indices.componentType);
      if (target >= a.count) throw SceneError(fmt::format("{}: sparse index {} is past the accessor's {} elements", where, target, a.count));
      for (int c = 0; c < nc; ++c) {
        out[size_t(target) * nc + c] = decode(vs.base + size_t(k) * element + size_t(c) * cs, a.componentType, normalized);
      }
    }
  }
  for (size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(out[i])) throw SceneError(fmt::format("{}: element {} is not a finite number", where, i / size_t(nc)));
  }
  return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int index, const std::string& file) {
  const tinygltf::Accessor& a = accessor_at(model, index, file);
  const std::string where = where_of(a, index, file);
  if (a.type != TINYGLTF_TYPE_SCALAR) throw SceneError(fmt::format("{}: indices must be SCALAR", where));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    throw SceneError(fmt::format("{}: indices must be unsigned byte, short or int", where));
  }
  if (a.sparse.isSparse) {
    // rare for indices: decode through the generic path, which applies the substitution
    std::vector<uint32_t> out;
    for (float f : read_floats(model, index, 1, file)) out.push_back(uint32_t(f));
    return out;
  }
  const size_t cs = size_t(component_size(a.componentType));
  std::vector<uint32_t> out(a.count, 0);
  if (a.bufferView < 0) return out;
  const Span s = view_span(model, a.bufferView, a.byteOffset, a.count, cs, true, where);
  for (size_t i = 0; i < a.count; ++i) out[i] = decode_index(s.base + i * s.stride, a.componentType);
  return out;
}

}  // namespace lancer::gltf
