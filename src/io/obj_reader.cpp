// OBJ parsing with from_chars; vertices are de-duplicated per (position, uv, normal) triple.
#include "lancer/io/obj_reader.h"

#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

namespace lancer {
namespace {

struct Cursor {
  std::string_view s;
  void skip_space() {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  }
  bool done() {
    skip_space();
    return s.empty();
  }
  bool number(float& v) {
    skip_space();
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc()) return false;
    s.remove_prefix(size_t(r.ptr - s.data()));
    return true;
  }
  bool integer(long& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc()) return false;
    s.remove_prefix(size_t(r.ptr - s.data()));
    return true;
  }
};

struct VertexKey {
  long p, t, n;
};

/// The mesh vertex of each distinct (position, uv, normal) triple, numbered in order of first use.
/// Keyed by the position index: a table indexed by it holds the first vertex made from that position
/// and each vertex links to the next one sharing it (usually none), so a lookup is an array read,
/// not a hash-map node.
class VertexTable {
 public:
  static constexpr uint32_t kNone = ~uint32_t(0);
  /// (vertex id, whether it was just made) for k; a new vertex gets id `next_id`.
  std::pair<uint32_t, bool> find_or_add(const VertexKey& k, uint32_t next_id) {
    if (size_t(k.p) >= m_head.size()) m_head.resize(std::max(size_t(k.p) + 1, m_head.size() * 2), kNone);
    for (uint32_t v = m_head[size_t(k.p)]; v != kNone; v = m_next[v]) {
      if (m_tn[v].first == k.t && m_tn[v].second == k.n) return {v, false};
    }
    m_tn.emplace_back(k.t, k.n);
    m_next.push_back(m_head[size_t(k.p)]);
    m_head[size_t(k.p)] = next_id;
    return {next_id, true};
  }

 private:
  std::vector<uint32_t> m_head;                  // per position index: a vertex made from it, or kNone
  std::vector<uint32_t> m_next;                  // per vertex: the next vertex with the same position
  std::vector<std::pair<long, long>> m_tn;       // per vertex: its (uv, normal) indices
};

}  // namespace

TriangleMesh parse_obj(const std::string& text, const std::string& file) {
  std::vector<Vec3> positions, normals;
  std::vector<Vec2> uvs;
  TriangleMesh mesh;
  VertexTable remap;
  bool any_uv = false, any_normal = false;
  std::vector<VertexKey> face;
  std::vector<uint32_t> ids;

  size_t line_no = 0, pos = 0;
  auto fail = [&](const std::string& what) -> void {
    throw SceneError(fmt::format("{}:{}: {}", file, line_no, what));
  };
  // resolve a 1-based or negative OBJ index against count
  auto resolve = [&](long i, size_t count, const char* what) -> long {
    const long r = i > 0 ? i - 1 : long(count) + i;
    if (i == 0 || r < 0 || r >= long(count)) fail(fmt::format("{} index {} is out of range (have {})", what, i, count));
    return r;
  };

  while (pos < text.size()) {
    ++line_no;
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    Cursor c{std::string_view(text).substr(pos, end - pos)};
    pos = end + 1;
    c.skip_space();
    if (c.s.empty() || c.s.front() == '#') continue;
    const size_t sp = c.s.find_first_of(" \t");
    const std::string_view tag = c.s.substr(0, sp);
    c.s.remove_prefix(tag.size());
    if (tag == "v" || tag == "vn") {
      Vec3 v;
      if (!c.number(v.x) || !c.number(v.y) || !c.number(v.z)) fail(fmt::format("expected 3 numbers after '{}'", tag));
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) fail("non-finite coordinate");
      (tag == "v" ? positions : normals).push_back(v);
    } else if (tag == "vt") {
      Vec2 t;
      if (!c.number(t.x)) fail("expected a number after 'vt'");
      if (!c.number(t.y)) t.y = 0.0f;
      uvs.push_back(t);
    } else if (tag == "f") {
      face.clear();
      while (!c.done()) {
        VertexKey k{-1, -1, -1};
        long i;
        if (!c.integer(i)) fail("expected a vertex index in 'f'");
        k.p = resolve(i, positions.size(), "position");
        if (!c.s.empty() && c.s.front() == '/') {
          c.s.remove_prefix(1);
          if (!c.s.empty() && c.s.front() != '/') {
            if (!c.integer(i)) fail("expected a texture index in 'f'");
            k.t = resolve(i, uvs.size(), "texture coordinate");
          }
          if (!c.s.empty() && c.s.front() == '/') {
            c.s.remove_prefix(1);
            if (!c.integer(i)) fail("expected a normal index in 'f'");
            k.n = resolve(i, normals.size(), "normal");
          }
        }
        if (!c.s.empty() && c.s.front() != ' ' && c.s.front() != '\t' && c.s.front() != '\r') {
          fail("unexpected character in 'f'");
        }
        face.push_back(k);
      }
      if (face.size() < 3) fail("a face needs at least 3 vertices");
      ids.clear();
      for (const VertexKey& k : face) {
        const auto [id, inserted] = remap.find_or_add(k, uint32_t(mesh.positions.size()));
        if (inserted) {
          mesh.positions.push_back(positions[size_t(k.p)]);
          mesh.uvs.push_back(k.t >= 0 ? uvs[size_t(k.t)] : Vec2(0.0f));
          mesh.normals.push_back(k.n >= 0 ? normals[size_t(k.n)] : Vec3(0.0f));
          any_uv |= k.t >= 0;
          any_normal |= k.n >= 0;
        }
        ids.push_back(id);
      }
      for (size_t i = 1; i + 1 < ids.size(); ++i) mesh.indices.insert(mesh.indices.end(), {ids[0], ids[i], ids[i + 1]});
    } else if (tag == "o" || tag == "g" || tag == "s" || tag == "usemtl" || tag == "mtllib" || tag == "l" || tag == "p") {
      if (tag == "mtllib" || tag == "usemtl") warn_once("obj-mtl", file + ": OBJ materials are ignored; the scene file assigns the material");
    } else {
      fail(fmt::format("unknown statement '{}'", tag));
    }
  }
  if (mesh.indices.empty()) throw SceneError(fmt::format("{}: no faces", file));
  if (!any_uv) mesh.uvs.clear();
  if (!any_normal) mesh.normals.clear();
  return mesh;
}

TriangleMesh read_obj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(fmt::format("{}: cannot open OBJ file", path));
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > (uint64_t(8) << 30)) {
    throw SceneError(fmt::format("{}: {:.1f} GiB OBJ file is over the 8 GiB limit", path, double(bytes) / (1 << 30)));
  }
  // one read into a string of the file's size (a stringstream copies the text twice)
  std::string text;
  if (!ec) {
    text.resize(size_t(bytes));
    in.read(text.data(), std::streamsize(bytes));
    text.resize(size_t(in.gcount()));
  }
  if (ec || in.bad()) {
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  TriangleMesh mesh = parse_obj(text, path);
  mesh.name = path;
  return mesh;
}

}  // namespace lancer
