#include "coif/io/gltf.h"

// The prebuilt libtinygltf holds the implementation; this is only its declarations.
#include <tiny_gltf.h>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "coif/core/json_depth.h"
#include "coif/core/log.h"
#include "coif/io/atomic_file.h"
#include "coif/version.h"

namespace coif::io {
namespace fs = std::filesystem;

namespace {

constexpr float kMetresPerCm = 0.01f;
constexpr int kModeLines = 1;
constexpr int kModeLineStrip = 3;
constexpr int kModeTriangles = 4;

std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// ---------------------------------------------------------------------------------------------
// Writing

// One buffer for everything; one buffer view per accessor, so no view needs a byteStride.
struct ModelBuilder {
  tinygltf::Model model;

  ModelBuilder() { model.buffers.emplace_back(); }

  int add_view(const void* data, std::size_t bytes, int target) {
    auto& buf = model.buffers[0].data;
    buf.resize((buf.size() + 3) & ~std::size_t{3});  // 4-byte alignment for every view
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
  }

  int add_vec3(const std::vector<glm::vec3>& v, bool with_bounds) {
    tinygltf::Accessor a;
    a.bufferView = add_view(v.data(), v.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = v.size();
    if (with_bounds) {
      // The validator compares min/max with the stored floats exactly: take them from v itself.
      glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
      for (const glm::vec3& p : v) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      a.minValues = {lo.x, lo.y, lo.z};
      a.maxValues = {hi.x, hi.y, hi.z};
    }
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  }

  int add_floats(const std::vector<float>& v) {
    tinygltf::Accessor a;
    a.bufferView = add_view(v.data(), v.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = v.size();
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  }

  int add_indices(const std::vector<std::uint32_t>& v) {
    tinygltf::Accessor a;
    a.bufferView = add_view(v.data(), v.size() * sizeof(std::uint32_t),
                            TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = v.size();
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  }
};

tinygltf::Value number_value(std::size_t n) {
  if (n <= static_cast<std::size_t>(std::numeric_limits<int>::max()))
    return tinygltf::Value(static_cast<int>(n));
  return tinygltf::Value(static_cast<double>(n));
}

Status check_head(const MeshView& head) {
  if (head.positions.empty() || head.triangles.empty())
    return bad_input("the head mesh has no vertices or no triangles; export without the head, or pass the mesh");
  if (head.triangles.size() % 3 != 0)
    return internal_error(fmt::format("the head mesh has {} triangle indices, not a multiple of 3",
                                      head.triangles.size()));
  if (!head.normals.empty() && head.normals.size() != head.positions.size())
    return internal_error(fmt::format("the head mesh has {} normals for {} vertices",
                                      head.normals.size(), head.positions.size()));
  for (std::size_t i = 0; i < head.triangles.size(); ++i)
    if (head.triangles[i] >= head.positions.size())
      return internal_error(fmt::format("head mesh triangle {} uses vertex {} of {}", i / 3,
                                        head.triangles[i], head.positions.size()));
  for (const glm::vec3& p : head.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return bad_input("the head mesh has a vertex that is not a finite number");
  return {};
}

// glTF requires unit-length normals (the validator reports anything else as an error).
std::vector<glm::vec3> head_normals(const MeshView& head) {
  std::vector<glm::vec3> n(head.positions.size(), glm::vec3(0.0f));
  if (!head.normals.empty()) {
    std::copy(head.normals.begin(), head.normals.end(), n.begin());
  } else {
    // Area-weighted: the unnormalised cross product is twice the triangle's area.
    for (std::size_t t = 0; t + 2 < head.triangles.size(); t += 3) {
      const std::uint32_t a = head.triangles[t], b = head.triangles[t + 1], c = head.triangles[t + 2];
      const glm::vec3 fn = glm::cross(head.positions[b] - head.positions[a],
                                      head.positions[c] - head.positions[a]);
      n[a] += fn;
      n[b] += fn;
      n[c] += fn;
    }
  }
  for (glm::vec3& v : n) {
    const float len = glm::length(v);
    // Unused vertices and degenerate fans have no direction; +y keeps the accessor valid.
    v = (len > 0.0f && std::isfinite(len)) ? v / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return n;
}

std::string percent_encode(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~')
      out += static_cast<char>(c);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

tinygltf::Model build_model(const Strands& s, const ExportOptions& options) {
  ModelBuilder b;
  tinygltf::Model& m = b.model;
  m.asset.version = "2.0";
  m.asset.generator = std::string("Coif ") + COIF_VERSION_STRING;

  // Hair: positions and widths in metres (glTF's unit).
  std::vector<glm::vec3> pos(s.point_count());
  std::vector<float> width(s.point_count());
  for (std::size_t p = 0; p < s.point_count(); ++p) {
    pos[p] = s.positions[p] * kMetresPerCm;
    width[p] = 2.0f * s.radius[p] * kMetresPerCm;
  }
  std::vector<std::uint32_t> idx;
  idx.reserve(2 * (s.point_count() - s.strand_count()));
  for (std::size_t i = 0; i < s.strand_count(); ++i)
    for (std::uint32_t p = s.offsets[i]; p + 1 < s.offsets[i + 1]; ++p) {
      idx.push_back(p);
      idx.push_back(p + 1);
    }

  tinygltf::Primitive hair;
  hair.mode = kModeLines;
  hair.indices = b.add_indices(idx);
  hair.attributes["POSITION"] = b.add_vec3(pos, true);
  hair.attributes["_WIDTH"] = b.add_floats(width);
  if (!s.color.empty()) {
    std::vector<glm::vec3> c(s.color.size());
    // glTF defines float colours on [0,1]; Strands promises that range, this enforces it.
    for (std::size_t p = 0; p < c.size(); ++p) c[p] = glm::clamp(s.color[p], 0.0f, 1.0f);
    hair.attributes["COLOR_0"] = b.add_vec3(c, false);
  }
  tinygltf::Mesh hair_mesh;
  hair_mesh.name = "hair";
  hair_mesh.primitives.push_back(hair);
  tinygltf::Value::Object coif{{"strand_count", number_value(s.strand_count())},
                               {"point_count", number_value(s.point_count())},
                               {"units", tinygltf::Value(std::string("m"))},
                               {"width", tinygltf::Value(std::string("diameter"))}};
  hair_mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"coif", tinygltf::Value(coif)}});
  m.meshes.push_back(hair_mesh);
  tinygltf::Node hair_node;
  hair_node.name = "hair";
  hair_node.mesh = 0;
  m.nodes.push_back(hair_node);

  if (options.head) {
    const MeshView& head = *options.head;
    std::vector<glm::vec3> hp(head.positions.size());
    for (std::size_t v = 0; v < hp.size(); ++v) hp[v] = head.positions[v] * kMetresPerCm;
    std::vector<std::uint32_t> tri(head.triangles.begin(), head.triangles.end());
    tinygltf::Primitive prim;
    prim.mode = kModeTriangles;
    prim.indices = b.add_indices(tri);
    prim.attributes["POSITION"] = b.add_vec3(hp, true);
    prim.attributes["NORMAL"] = b.add_vec3(head_normals(head), false);
    tinygltf::Mesh mesh;
    mesh.name = "head";
    mesh.primitives.push_back(prim);
    m.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = "head";
    node.mesh = 1;
    m.nodes.push_back(node);
  }

  tinygltf::Scene scene;
  scene.name = "coif";
  for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n) scene.nodes.push_back(n);
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  m.buffers[0].name = "coif";
  return m;
}

// ---------------------------------------------------------------------------------------------
// Reading

// State for tinygltf's file callbacks: only regular files inside `root` (after resolving
// symlinks), and no more than `budget` bytes in all.
struct FsGuard {
  fs::path root;  // canonical folder of the .gltf
  std::uint64_t budget = 0;
  std::string refusal;  // first refusal, for the user-facing message
};

bool inside(const fs::path& root, const fs::path& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) return false;
  auto [r, q] = std::mismatch(root.begin(), root.end(), c.begin(), c.end());
  return r == root.end() && q != c.end();
}

bool guard_file_exists(const std::string& path, void* user) {
  auto* g = static_cast<FsGuard*>(user);
  if (!inside(g->root, path)) {
    // tinygltf also tries "./uri" (the working folder) after the file's folder; that fallback
    // is always refused, silently, so a missing file still reads as "File not found".
    if (g->refusal.empty() && path.rfind("./", 0) != 0)
      g->refusal = fmt::format("refused to read {}: it is outside the file's folder {}", path,
                               g->root.string());
    return false;
  }
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string guard_expand(const std::string& path, void*) {
  return path;  // never shell-expand (tinygltf's default calls wordexp)
}

bool guard_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                void* user) {
  auto* g = static_cast<FsGuard*>(user);
  if (!guard_file_exists(path, user)) {
    if (err) *err = g->refusal.empty() ? "not a regular file" : g->refusal;
    return false;
  }
  auto bytes = read_file(path, g->budget);
  if (!bytes) {
    if (g->refusal.empty()) g->refusal = bytes.error().message + " (with the .gltf, all its buffers count)";
    if (err) *err = bytes.error().message;
    return false;
  }
  g->budget -= bytes->size();
  *out = std::move(*bytes);
  return true;
}

bool guard_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing is disabled while reading";
  return false;
}

bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;  // hair needs no textures; never run an image decoder on untrusted bytes
}

std::string percent_decode(const std::string& s) {
  // Mirrors tinygltf's dlib::urldecode, so the check sees the path tinygltf will open.
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size()) {
      auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return 0;
      };
      out += static_cast<char>(hex(s[i + 1]) << 4 | hex(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// Why a URI may not be read, or empty when it may: data: URIs and plain relative paths that
// stay inside the file's folder.
std::string uri_problem(const std::string& uri) {
  if (uri.rfind("data:", 0) == 0) return {};
  const std::string d = percent_decode(uri);
  if (d.find('\0') != std::string::npos) return "contains a NUL byte";
  if (!d.empty() && (d[0] == '/' || d[0] == '\\')) return "is an absolute path";
  const auto colon = d.find(':');
  const auto slash = d.find_first_of("/\\");
  if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
    return "has a scheme or drive letter (only data: URIs and relative file names are read)";
  std::size_t start = 0;
  while (start <= d.size()) {
    const std::size_t end = std::min(d.find_first_of("/\\", start), d.size());
    if (d.compare(start, end - start, "..") == 0) return "leads out of the file's folder with \"..\"";
    start = end + 1;
  }
  return {};
}

// Pre-parses the JSON to refuse escaping URIs with a message naming the object, before
// tinygltf's own lookup (which joins "../" and, with its "." search path, the working folder).
Status check_uris(std::string_view json_text, const std::string& what) {
  const nlohmann::json j = nlohmann::json::parse(json_text.begin(), json_text.end(), nullptr, false);
  if (j.is_discarded())
    return bad_input(what + ": is not valid glTF JSON (the text does not parse); re-export the file");
  for (const char* kind : {"buffers", "images"}) {
    auto it = j.find(kind);
    if (it == j.end() || !it->is_array()) continue;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& o = (*it)[i];
      if (!o.is_object() || !o.contains("uri") || !o["uri"].is_string()) continue;
      const std::string uri = o["uri"].get<std::string>();
      const std::string why = uri_problem(uri);
      if (!why.empty())
        return bad_input(fmt::format(
            "{}: refused {} {}'s uri \"{}\": it {}. Coif reads only data: URIs and files beside "
            "the .gltf; copy the file next to it and name it plainly, or use a .glb",
            what, std::string_view(kind).substr(0, std::strlen(kind) - 1), i, uri.substr(0, 200), why));
    }
  }
  return {};
}

struct Accessed {
  std::vector<float> values;  // count * components, normalised integers mapped to [0,1]
  int components = 0;
  std::size_t count = 0;
};

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

// Reads an accessor with full bounds checks (the file is untrusted): float components, or
// unsigned integers (as values, or normalised to [0,1] when the accessor says so).
Result<Accessed> read_accessor(const tinygltf::Model& m, int index, const std::string& what) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size()))
    return bad_input(fmt::format("{}: accessor {} does not exist", what, index));
  const tinygltf::Accessor& a = m.accessors[index];
  const std::string me = fmt::format("{}: accessor {}", what, index);
  if (a.sparse.isSparse) return bad_input(me + " is sparse; Coif reads only plain accessors");
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m.bufferViews.size()))
    return bad_input(me + " has no buffer view (zero-filled accessors are not supported)");
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  if (v.buffer < 0 || v.buffer >= static_cast<int>(m.buffers.size()))
    return bad_input(me + ": its buffer view names a buffer that does not exist");
  const auto& data = m.buffers[v.buffer].data;
  const int nc = component_count(a.type);
  int cs = 0;
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: cs = 4; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: cs = 2; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: cs = 1; break;
    default: break;
  }
  if (nc == 0 || cs == 0)
    return bad_input(me + " has a type Coif does not read (expected float or unsigned scalars/vectors)");
  const std::uint64_t elem = std::uint64_t(nc) * cs;
  const std::uint64_t stride = v.byteStride ? v.byteStride : elem;
  if (a.count == 0) return bad_input(me + " is empty (count 0)");
  const std::uint64_t end_in_view = a.byteOffset + stride * (a.count - 1) + elem;
  if (stride < elem || std::uint64_t(v.byteOffset) + v.byteLength > data.size() ||
      end_in_view > v.byteLength)
    return bad_input(fmt::format("{} reaches past the end of its buffer ({} elements of {} bytes, "
                                 "stride {}, in a view of {} bytes): the file is damaged",
                                 me, a.count, elem, stride, v.byteLength));
  Accessed r;
  r.components = nc;
  r.count = a.count;
  r.values.resize(a.count * nc);
  const unsigned char* base = data.data() + v.byteOffset + a.byteOffset;
  for (std::size_t i = 0; i < a.count; ++i) {
    const unsigned char* e = base + i * stride;
    for (int c = 0; c < nc; ++c) {
      float f = 0.0f;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&f, e + 4 * c, 4); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t u;
          std::memcpy(&u, e + 4 * c, 4);
          f = a.normalized ? float(double(u) / 4294967295.0) : float(u);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t u;
          std::memcpy(&u, e + 2 * c, 2);
          f = a.normalized ? u / 65535.0f : float(u);
          break;
        }
        default: f = a.normalized ? e[c] / 255.0f : float(e[c]);
      }
      r.values[i * nc + c] = f;
    }
  }
  return r;
}

// Indices are exact integers, so they get their own reader rather than going through floats.
Result<std::vector<std::uint32_t>> read_indices(const tinygltf::Model& m, int index,
                                                const std::string& what) {
  const tinygltf::Accessor& a = m.accessors[index];
  if (a.type != TINYGLTF_TYPE_SCALAR ||
      (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT &&
       a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE))
    return bad_input(fmt::format("{}: index accessor {} is not unsigned integer scalars", what, index));
  auto checked = read_accessor(m, index, what);  // bounds checks
  COIF_TRY(checked);
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  const int cs = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ? 4
                 : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2 : 1;
  const std::size_t stride = v.byteStride ? v.byteStride : cs;
  const unsigned char* base = m.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset;
  std::vector<std::uint32_t> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i) {
    const unsigned char* e = base + i * stride;
    if (cs == 4) std::memcpy(&out[i], e, 4);
    else if (cs == 2) { std::uint16_t u; std::memcpy(&u, e, 2); out[i] = u; }
    else out[i] = e[0];
  }
  return out;
}

// Chains undirected segments into polylines. Returns each chain as a list of vertex indices,
// ordered by the chain's first vertex, which is the end with the smaller index.
Result<std::vector<std::vector<std::uint32_t>>> chain_segments(
    std::size_t vertex_count, std::span<const std::uint32_t> pairs, const std::string& what) {
  std::vector<std::int64_t> nb(2 * vertex_count, -1);
  std::vector<std::uint8_t> deg(vertex_count, 0);
  std::size_t degenerate = 0;
  for (std::size_t s = 0; s + 1 < pairs.size(); s += 2) {
    const std::uint32_t a = pairs[s], b = pairs[s + 1];
    if (a >= vertex_count || b >= vertex_count)
      return bad_input(fmt::format("{}: segment {} uses vertex {} but the primitive has {} vertices",
                                   what, s / 2, std::max(a, b), vertex_count));
    if (a == b) {
      ++degenerate;
      continue;
    }
    for (std::uint32_t v : {a, b})
      if (deg[v] == 2)
        return bad_input(fmt::format("{}: vertex {} joins three or more segments (a branching "
                                     "curve); Coif strands are simple polylines",
                                     what, v));
    nb[2 * a + deg[a]++] = b;
    nb[2 * b + deg[b]++] = a;
  }
  if (degenerate) log::warning("{}: skipped {} zero-length segments", what, degenerate);

  std::vector<std::vector<std::uint32_t>> chains;
  std::vector<std::uint8_t> seen(vertex_count, 0);
  for (std::size_t start = 0; start < vertex_count; ++start) {
    if (deg[start] != 1 || seen[start]) continue;
    std::vector<std::uint32_t> chain;
    std::int64_t cur = static_cast<std::int64_t>(start);
    while (cur >= 0) {
      chain.push_back(static_cast<std::uint32_t>(cur));
      seen[cur] = 1;
      std::int64_t next = -1;
      for (int k = 0; k < deg[cur]; ++k)
        if (!seen[nb[2 * cur + k]]) next = nb[2 * cur + k];
      cur = next;
    }
    chains.push_back(std::move(chain));
  }
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (deg[v] && !seen[v])
      return bad_input(fmt::format("{}: the segments through vertex {} form a closed loop; Coif "
                                   "strands need a root and a tip",
                                   what, v));
  return chains;
}

glm::dmat4 local_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[4 * c + r];
    return m;
  }
  glm::dmat4 m(1.0);
  if (n.translation.size() == 3) {
    glm::dmat4 t(1.0);
    t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
    m = m * t;
  }
  if (n.rotation.size() == 4)
    m = m * glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) {
    glm::dmat4 s(1.0);
    s[0][0] = n.scale[0];
    s[1][1] = n.scale[1];
    s[2][2] = n.scale[2];
    m = m * s;
  }
  return m;
}

struct Collected {
  Strands strands;
  std::size_t primitives = 0, with_color = 0;
  std::vector<std::vector<glm::vec3>> colors;  // per primitive, merged at the end
};

Status collect_primitive(const tinygltf::Model& m, int mesh_index, std::size_t prim_index,
                         const glm::dmat4& world, const ImportOptions& options,
                         const std::string& what, Collected& out) {
  const tinygltf::Primitive& prim = m.meshes[mesh_index].primitives[prim_index];
  if (prim.mode != kModeLines && prim.mode != kModeLineStrip) {
    if (prim.mode != kModeTriangles && prim.mode != -1)
      log::warning("{}: mesh {} primitive {} has mode {}, which holds no hair; skipped", what,
                   mesh_index, prim_index, prim.mode);
    return {};
  }
  const std::string me = fmt::format("{}: mesh {} primitive {}", what, mesh_index, prim_index);
  auto pos_it = prim.attributes.find("POSITION");
  if (pos_it == prim.attributes.end()) return bad_input(me + " has lines but no POSITION");
  auto pos = read_accessor(m, pos_it->second, me);
  COIF_TRY(pos);
  if (pos->components != 3 || m.accessors[pos_it->second].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    return bad_input(me + ": POSITION is not float VEC3");
  const std::size_t V = pos->count;

  std::vector<float> width;
  if (auto w = prim.attributes.find("_WIDTH"); w != prim.attributes.end()) {
    auto wa = read_accessor(m, w->second, me);
    COIF_TRY(wa);
    if (wa->components != 1 || wa->count != V)
      return bad_input(me + ": _WIDTH must be one float per vertex");
    width = std::move(wa->values);
  }
  std::vector<glm::vec3> color;
  if (auto c = prim.attributes.find("COLOR_0"); c != prim.attributes.end()) {
    auto ca = read_accessor(m, c->second, me);
    COIF_TRY(ca);
    if (ca->components < 3 || ca->count != V)
      return bad_input(me + ": COLOR_0 must be one RGB or RGBA colour per vertex");
    color.resize(V);
    for (std::size_t v = 0; v < V; ++v)
      color[v] = {ca->values[v * ca->components], ca->values[v * ca->components + 1],
                  ca->values[v * ca->components + 2]};
  }

  std::vector<std::uint32_t> indices;
  if (prim.indices >= 0) {
    auto ia = read_indices(m, prim.indices, me);
    COIF_TRY(ia);
    indices = std::move(*ia);
  } else {
    indices.resize(V);
    for (std::size_t v = 0; v < V; ++v) indices[v] = static_cast<std::uint32_t>(v);
  }

  std::vector<std::vector<std::uint32_t>> chains;
  if (prim.mode == kModeLines) {
    if (indices.size() % 2)
      return bad_input(fmt::format("{}: LINES with an odd number of indices ({})", me, indices.size()));
    auto ch = chain_segments(V, indices, me);
    COIF_TRY(ch);
    chains = std::move(*ch);
  } else {
    for (std::uint32_t i : indices)
      if (i >= V) return bad_input(fmt::format("{}: index {} is past its {} vertices", me, i, V));
    chains.push_back(std::move(indices));
  }

  // glTF is in metres; a node's scale scales widths too (by the cube root of the volume scale).
  const double det = std::abs(glm::determinant(glm::dmat3(world)));
  const float width_scale = static_cast<float>(std::cbrt(det) * 100.0);
  Strands& s = out.strands;
  std::vector<glm::vec3> prim_color;
  for (const auto& chain : chains) {
    if (chain.size() < 2) continue;
    for (std::uint32_t v : chain) {
      const float* p = &pos->values[3 * v];
      const glm::dvec4 w = world * glm::dvec4(p[0], p[1], p[2], 1.0);
      s.positions.push_back(glm::vec3(glm::dvec3(w) * 100.0));
      s.radius.push_back(width.empty() ? options.default_radius_cm : 0.5f * width[v] * width_scale);
      if (!color.empty()) prim_color.push_back(color[v]);
    }
    s.offsets.push_back(static_cast<std::uint32_t>(s.positions.size()));
  }
  ++out.primitives;
  if (!color.empty()) ++out.with_color;
  out.colors.push_back(std::move(prim_color));
  return {};
}

}  // namespace

Status write_gltf(const Strands& strands, const fs::path& path, const ExportOptions& options) {
  const std::string name = path.string();
  const std::string ext = lower_extension(path);
  if (ext != ".gltf" && ext != ".glb")
    return bad_input(name + ": write_gltf writes .gltf or .glb, not \"" + ext + "\"");
  if (strands.strand_count() == 0)
    return bad_input(name + ": there are no strands to export (glTF accessors cannot be empty); "
                     "grow or load hair first");
  COIF_TRY(validate(strands, name));
  if (options.head) {
    Status ok = check_head(*options.head);
    if (!ok) return ok.error().prepend(name);
  }

  tinygltf::Model model = build_model(strands, options);
  tinygltf::TinyGLTF writer;
  std::ostringstream text;
  if (ext == ".glb") {
    writer.WriteGltfSceneToStream(&model, text, false, true);
  } else if (options.gltf_buffers == GltfBuffers::Embedded) {
    writer.WriteGltfSceneToStream(&model, text, options.gltf_pretty_json, false);
  } else {
    // tinygltf's own separate-.bin writer opens the files directly (not atomically), so the
    // buffer is written here and the JSON is given its uri afterwards. Serialising without the
    // data also skips a base64 encoding of the whole buffer.
    std::vector<unsigned char> data = std::move(model.buffers[0].data);
    model.buffers[0].data.clear();
    writer.WriteGltfSceneToStream(&model, text, false, false);
    nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
    if (j.is_discarded() || !j.contains("buffers"))
      return internal_error(name + ": tinygltf produced JSON that does not parse");
    const fs::path bin = fs::path(path).replace_extension(".bin");
    j["buffers"][0]["byteLength"] = data.size();
    j["buffers"][0]["uri"] = percent_encode(bin.filename().string());
    COIF_TRY(write_file_atomic(bin, data));
    const std::string out = j.dump(options.gltf_pretty_json ? 2 : -1) + "\n";
    return write_file_atomic(path, {reinterpret_cast<const std::uint8_t*>(out.data()), out.size()});
  }
  const std::string out = text.str();
  return write_file_atomic(path, {reinterpret_cast<const std::uint8_t*>(out.data()), out.size()});
}

Result<Strands> read_gltf(const fs::path& path, const ImportOptions& options) {
  const std::string name = path.string();
  auto bytes = read_file(path, options.max_file_bytes);
  COIF_TRY(bytes);
  if (bytes->size() > std::numeric_limits<unsigned int>::max())
    return bad_input(name + ": glTF files over 4 GiB are not supported");

  const bool glb = bytes->size() >= 4 && std::memcmp(bytes->data(), "glTF", 4) == 0;
  std::string_view json_text;
  if (glb) {
    // 12-byte header, then the JSON chunk: uint32 length, uint32 type "JSON", data.
    if (bytes->size() < 20)
      return bad_input(name + ": the GLB file is too short for its header: the file is truncated");
    std::uint32_t len = 0, type = 0;
    std::memcpy(&len, bytes->data() + 12, 4);
    std::memcpy(&type, bytes->data() + 16, 4);
    if (type != 0x4E4F534Au || len > bytes->size() - 20)
      return bad_input(name + ": the GLB's first chunk is not a complete JSON chunk: the file is damaged");
    json_text = {reinterpret_cast<const char*>(bytes->data()) + 20, len};
  } else {
    json_text = {reinterpret_cast<const char*>(bytes->data()), bytes->size()};
  }
  // Before tinygltf: its conversion of "extras" recurses per level (200,000 levels: SIGSEGV).
  if (const JsonDepth d = scan_json_depth(json_text); d.too_deep())
    return bad_input(name + ": " + json_depth_message(d, "a glTF file", 5,
                                                      "the file is corrupt; re-export it"));
  COIF_TRY(check_uris(json_text, name));

  std::error_code ec;
  FsGuard guard;
  guard.root = fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec);
  guard.budget = options.max_file_bytes - bytes->size();
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&guard_file_exists, &guard_expand, &guard_read, &guard_write, &guard});
  loader.SetImageLoader(&skip_image, nullptr);
  tinygltf::Model m;
  std::string err, warn;
  const bool ok =
      glb ? loader.LoadBinaryFromMemory(&m, &err, &warn, bytes->data(),
                                        static_cast<unsigned int>(bytes->size()), guard.root.string())
          : loader.LoadASCIIFromString(&m, &err, &warn, json_text.data(),
                                       static_cast<unsigned int>(json_text.size()), guard.root.string());
  if (!warn.empty()) log::warning("{}: {}", name, warn);
  if (!ok) {
    while (!err.empty() && err.back() == '\n') err.pop_back();
    if (!guard.refusal.empty()) return bad_input(name + ": " + guard.refusal);
    return bad_input(name + ": not a readable glTF file: " + err);
  }

  Collected c;
  // Walk the default scene with world matrices; a node reached twice means a cyclic graph,
  // which the glTF spec forbids and which would otherwise recurse forever.
  if (!m.scenes.empty()) {
    const int si = m.defaultScene >= 0 && m.defaultScene < int(m.scenes.size()) ? m.defaultScene : 0;
    std::vector<std::uint8_t> visited(m.nodes.size(), 0);
    std::vector<std::pair<int, glm::dmat4>> stack;
    for (int n : m.scenes[si].nodes) stack.push_back({n, glm::dmat4(1.0)});
    while (!stack.empty()) {
      auto [n, parent] = stack.back();
      stack.pop_back();
      if (n < 0 || n >= int(m.nodes.size()))
        return bad_input(fmt::format("{}: the scene names node {}, which does not exist", name, n));
      if (visited[n]++)
        return bad_input(fmt::format("{}: node {} is reached twice: the node graph is not a tree", name, n));
      const tinygltf::Node& node = m.nodes[n];
      const glm::dmat4 world = parent * local_matrix(node);
      if (node.mesh >= int(m.meshes.size()))
        return bad_input(fmt::format("{}: node {} names mesh {}, which does not exist", name, n, node.mesh));
      if (node.mesh >= 0)
        for (std::size_t p = 0; p < m.meshes[node.mesh].primitives.size(); ++p)
          COIF_TRY(collect_primitive(m, node.mesh, p, world, options, name, c));
      for (int child : node.children) stack.push_back({child, world});
    }
  } else {
    for (int mi = 0; mi < int(m.meshes.size()); ++mi)
      for (std::size_t p = 0; p < m.meshes[mi].primitives.size(); ++p)
        COIF_TRY(collect_primitive(m, mi, p, glm::dmat4(1.0), options, name, c));
  }
  if (c.primitives == 0)
    return bad_input(name + ": holds no LINES or LINE_STRIP primitives, so no hair strands; "
                     "export the hair as lines (Coif writes one LINES primitive with _WIDTH)");
  if (c.with_color == c.primitives) {
    for (auto& pc : c.colors) c.strands.color.insert(c.strands.color.end(), pc.begin(), pc.end());
  } else if (c.with_color > 0) {
    log::warning("{}: only {} of {} hair primitives have COLOR_0; colours are dropped", name,
                 c.with_color, c.primitives);
  }

  for (const tinygltf::Mesh& mesh : m.meshes) {
    if (!mesh.extras.Has("coif")) continue;
    const tinygltf::Value& count = mesh.extras.Get("coif").Get("strand_count");
    if (count.IsNumber() && count.GetNumberAsDouble() != double(c.strands.strand_count()))
      log::warning("{}: the file says it holds {} strands but its lines form {}; was it edited?",
                   name, count.GetNumberAsDouble(), c.strands.strand_count());
  }
  COIF_TRY(validate(c.strands, name));
  return std::move(c.strands);
}

}  // namespace coif::io
