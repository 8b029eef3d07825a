#include "coif/surfaces/ply.h"

#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "coif/io/atomic_file.h"

namespace coif::surfaces {
namespace {

template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes little-endian");
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.insert(out.end(), b, b + sizeof(T));
}

void put_text(std::vector<std::uint8_t>& out, const std::string& s) {
  out.insert(out.end(), s.begin(), s.end());
}

}  // namespace

Result<std::vector<std::uint8_t>> surfaces_to_ply(std::span<const GuideSurface> surfaces,
                                                  PlyEncoding encoding) {
  std::size_t nv = 0, nf = 0;
  for (const auto& s : surfaces) {
    COIF_TRY(check_surface(s));
    nv += s.vertices.size();
    nf += s.triangles.size();
  }
  std::vector<std::uint8_t> out;
  const bool ascii = encoding == PlyEncoding::Ascii;
  std::string h = "ply\n";
  h += ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
  h += fmt::format("comment coif guide surfaces: {}\n", surfaces.size());
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    std::string name = surfaces[i].name;
    for (char& c : name)
      if (c == '\n' || c == '\r') c = ' ';
    h += fmt::format("comment surface {}: {}\n", i, name);
  }
  h += fmt::format("element vertex {}\n", nv);
  h += "property float x\nproperty float y\nproperty float z\n";
  h += "property float flow_x\nproperty float flow_y\nproperty float flow_z\n";
  h += "property int surface\n";
  h += fmt::format("element face {}\n", nf);
  h += "property list uchar int vertex_indices\nend_header\n";
  put_text(out, h);
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const auto& s = surfaces[i];
    for (std::size_t v = 0; v < s.vertices.size(); ++v) {
      const auto& p = s.vertices[v];
      const auto& f = s.flow[v];
      if (ascii) {
        put_text(out, fmt::format("{} {} {} {} {} {} {}\n", float(p.x), float(p.y), float(p.z),
                                  float(f.x), float(f.y), float(f.z), i));
      } else {
        for (double c : {p.x, p.y, p.z, f.x, f.y, f.z}) put(out, static_cast<float>(c));
        put(out, static_cast<std::int32_t>(i));
      }
    }
  }
  std::int64_t base = 0;
  for (const auto& s : surfaces) {
    for (const auto& t : s.triangles) {
      const std::int64_t a = base + t.x, b = base + t.y, c = base + t.z;
      if (c > INT32_MAX || a > INT32_MAX || b > INT32_MAX)
        return bad_input("the guide surfaces have more than 2^31 vertices for one PLY file");
      if (ascii) {
        put_text(out, fmt::format("3 {} {} {}\n", a, b, c));
      } else {
        put(out, std::uint8_t{3});
        for (std::int64_t x : {a, b, c}) put(out, static_cast<std::int32_t>(x));
      }
    }
    base += static_cast<std::int64_t>(s.vertices.size());
  }
  return out;
}

Status write_surfaces_ply(std::span<const GuideSurface> surfaces,
                          const std::filesystem::path& path, PlyEncoding encoding) {
  auto bytes = surfaces_to_ply(surfaces, encoding);
  if (!bytes) return bytes.error();
  auto st = io::write_file_atomic(path, *bytes);
  if (!st) st.error().prepend(path.string());
  return st;
}

}  // namespace coif::surfaces
