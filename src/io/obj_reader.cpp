// OBJ parsing with from_chars, pieces of the file in parallel (TBB); vertices are de-duplicated per
// (position, uv, normal) triple in file order.
#include "lancer/io/obj_reader.h"

#include "lancer/core/error.h"
#include "lancer/core/log.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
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

namespace {

constexpr long kAbsent = std::numeric_limits<long>::min();  // no uv / normal index in a face vertex

/// One face as written: `count` (position, uv, normal) index triples from `first` in Chunk::indices,
/// and how many v / vt / vn lines its chunk had before it (relative indices count back from there).
struct RawFace {
  size_t first, line;
  uint32_t count, positions, uvs, normals;
};

/// A run of whole lines parsed before indices are resolved: the statements' data, the faces' raw
/// indices, the first mtllib/usemtl line and the first syntax error (which ends the chunk; a face
/// it interrupts is kept with the vertices read so far, whose indices are checked first).
struct Chunk {
  std::string_view text;
  size_t lines = 0, mtl_line = 0, error_line = 0;  // line numbers within the chunk, from 1
  std::vector<Vec3> positions, normals;
  std::vector<Vec2> uvs;
  std::vector<long> indices;
  std::vector<RawFace> faces;
  std::string error;
};

void parse_chunk(Chunk& c) {
  size_t pos = 0;
  while (pos < c.text.size()) {
    ++c.lines;
    size_t end = c.text.find('\n', pos);
    if (end == std::string_view::npos) end = c.text.size();
    Cursor l{c.text.substr(pos, end - pos)};
    pos = end + 1;
    l.skip_space();
    if (l.s.empty() || l.s.front() == '#') continue;
    const std::string_view tag = l.s.substr(0, l.s.find_first_of(" \t"));
    l.s.remove_prefix(tag.size());
    const auto fail = [&](std::string what) { c.error = std::move(what), c.error_line = c.lines; };
    if (tag == "v" || tag == "vn") {
      Vec3 v;
      if (!l.number(v.x) || !l.number(v.y) || !l.number(v.z)) return fail(fmt::format("expected 3 numbers after '{}'", tag));
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return fail("non-finite coordinate");
      (tag == "v" ? c.positions : c.normals).push_back(v);
    } else if (tag == "vt") {
      Vec2 t;
      if (!l.number(t.x)) return fail("expected a number after 'vt'");
      if (!l.number(t.y)) t.y = 0.0f;
      c.uvs.push_back(t);
    } else if (tag == "f") {
      c.faces.push_back({c.indices.size(), c.lines, 0, uint32_t(c.positions.size()), uint32_t(c.uvs.size()),
                         uint32_t(c.normals.size())});
      RawFace& f = c.faces.back();
      while (!l.done()) {
        long p, t = kAbsent, n = kAbsent;
        if (!l.integer(p)) return fail("expected a vertex index in 'f'");
        const char* error = nullptr;
        if (!l.s.empty() && l.s.front() == '/') {
          l.s.remove_prefix(1);
          if (!l.s.empty() && l.s.front() != '/' && !l.integer(t)) error = "expected a texture index in 'f'";
          if (!error && !l.s.empty() && l.s.front() == '/') {
            l.s.remove_prefix(1);
            if (!l.integer(n)) error = "expected a normal index in 'f'";
          }
        }
        if (!error && !l.s.empty() && l.s.front() != ' ' && l.s.front() != '\t' && l.s.front() != '\r') {
          error = "unexpected character in 'f'";
        }
        c.indices.insert(c.indices.end(), {p, t, n});
        ++f.count;
        if (error) return fail(error);
      }
    } else if (tag == "o" || tag == "g" || tag == "s" || tag == "usemtl" || tag == "mtllib" || tag == "l" || tag == "p") {
      if ((tag == "mtllib" || tag == "usemtl") && c.mtl_line == 0) c.mtl_line = c.lines;
    } else {
      return fail(fmt::format("unknown statement '{}'", tag));
    }
  }
}

/// Whole-line pieces of about `size` bytes (one piece for small texts).
std::vector<Chunk> split_lines(std::string_view text) {
  constexpr size_t kMin = size_t(1) << 20;
  const size_t size = std::max(kMin, text.size() / 16);
  std::vector<Chunk> chunks;
  for (size_t begin = 0; begin < text.size();) {
    size_t end = begin + size >= text.size() ? text.size() : text.find('\n', begin + size);
    end = end == std::string_view::npos ? text.size() : std::min(text.size(), end + 1);
    chunks.emplace_back().text = text.substr(begin, end - begin);
    begin = end;
  }
  return chunks;
}

}  // namespace

TriangleMesh parse_obj(const std::string& text, const std::string& file) {
  // the lines are parsed in parallel pieces; indices are then resolved and vertices de-duplicated in
  // file order, so the mesh and the first error reported are those of a reading from the top
  std::vector<Chunk> chunks = split_lines(text);
  tbb::parallel_for(size_t(0), chunks.size(), [&](size_t i) { parse_chunk(chunks[i]); });

  std::vector<Vec3> positions, normals;
  std::vector<Vec2> uvs;
  TriangleMesh mesh;
  VertexTable remap;
  bool any_uv = false, any_normal = false;
  std::vector<VertexKey> face;
  std::vector<uint32_t> ids;

  size_t line_no = 0, line_base = 0;
  auto fail = [&](const std::string& what) -> void {
    throw SceneError(fmt::format("{}:{}: {}", file, line_no, what));
  };
  // resolve a 1-based or negative OBJ index against count
  auto resolve = [&](long i, size_t count, const char* what) -> long {
    const long r = i > 0 ? i - 1 : long(count) + i;
    if (i == 0 || r < 0 || r >= long(count)) fail(fmt::format("{} index {} is out of range (have {})", what, i, count));
    return r;
  };
  const auto warn_mtl = [&] { warn_once("obj-mtl", file + ": OBJ materials are ignored; the scene file assigns the material"); };

  for (const Chunk& c : chunks) {
    const size_t p0 = positions.size(), t0 = uvs.size(), n0 = normals.size();
    positions.insert(positions.end(), c.positions.begin(), c.positions.end());
    uvs.insert(uvs.end(), c.uvs.begin(), c.uvs.end());
    normals.insert(normals.end(), c.normals.begin(), c.normals.end());
    bool mtl = c.mtl_line != 0 && (c.error.empty() || c.mtl_line < c.error_line);
    for (const RawFace& f : c.faces) {
      if (mtl && c.mtl_line < f.line) warn_mtl(), mtl = false;
      line_no = line_base + f.line;
      face.clear();
      for (uint32_t v = 0; v < f.count; ++v) {
        const long* raw = &c.indices[f.first + 3 * size_t(v)];
        VertexKey k{-1, -1, -1};
        k.p = resolve(raw[0], p0 + f.positions, "position");
        if (raw[1] != kAbsent) k.t = resolve(raw[1], t0 + f.uvs, "texture coordinate");
        if (raw[2] != kAbsent) k.n = resolve(raw[2], n0 + f.normals, "normal");
        face.push_back(k);
      }
      if (f.line == c.error_line) break;  // a face cut short by its syntax error, reported below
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
    }
    if (mtl) warn_mtl();
    if (!c.error.empty()) {
      line_no = line_base + c.error_line;
      fail(c.error);
    }
    line_base += c.lines;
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
