// Writing project files: the document as format-1.0 JSON in a fixed key order, and the atomic
// save (temporary file, fsync, backup, rename, fsync of the folder).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <random>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "coif/project/param_schema.h"
#include "coif/project/project_io.h"
#include "json_util.h"

namespace coif::project {

using detail::Json;

namespace {

Json vec(const glm::dvec2& v) { return Json::array({v.x, v.y}); }
Json vec(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }
Json vec(const glm::dvec4& v) { return Json::array({v.x, v.y, v.z, v.w}); }
Json name(auto e) { return std::string(to_string(e)); }

/// Unknown keys go after the known ones; a key the writer already wrote wins.
void put_extras(Json& j, const Extras& extras) {
  for (const auto& [k, raw] : extras) {
    if (j.contains(k)) continue;
    j[k] = Json::parse(raw, nullptr, /*allow_exceptions=*/false);
    if (j[k].is_discarded()) j[k] = raw;  // not JSON (set by hand): keep it as a string
  }
}

Json number(double v) {
  // Whole numbers in params read back as doubles either way; writing them as integers keeps
  // "iterations": 3 from becoming 3.0 in the file.
  if (std::isfinite(v) && std::floor(v) == v && std::fabs(v) < 9007199254740992.0)
    return static_cast<std::int64_t>(v);
  return v;
}

Json params(const Params& p) {
  Json j = Json::object();
  for (const auto& entry : p) {
    const std::string& k = entry.first;  // not a structured binding: clang 14 cannot capture one
    const auto& value = entry.second;
    std::visit([&](const auto& x) {
      using T = std::decay_t<decltype(x)>;
      if constexpr (std::is_same_v<T, double>) {
        j[k] = number(x);
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        Json a = Json::array();
        for (double d : x) a.push_back(number(d));
        j[k] = std::move(a);
      } else {
        j[k] = x;
      }
    }, value);
  }
  return j;
}

Json write(const Alignment& a) {
  Json j = Json::object();
  j["scale"] = a.scale;
  j["rotation"] = a.rotation;
  j["translation"] = vec(a.translation);
  Json lm = Json::array();
  for (const Landmark& l : a.landmarks) {
    Json e = Json::object();
    e["photo"] = vec(l.photo);
    e["head"] = vec(l.head);
    put_extras(e, l.extras);
    lm.push_back(std::move(e));
  }
  j["landmarks"] = std::move(lm);
  put_extras(j, a.extras);
  return j;
}

Json write(const Stroke& s) {
  Json j = Json::object();
  Json pts = Json::array();
  for (const glm::dvec2& p : s.points) pts.push_back(vec(p));
  j["points"] = std::move(pts);
  j["kind"] = name(s.kind);
  j["snap"] = s.snap;
  if (s.role != StrokeRole::Guide) j["role"] = name(s.role);
  Json depths = Json::array();
  for (const DepthOverride& d : s.depths) {
    Json e = Json::object();
    e["point"] = d.point;
    if (d.view >= 0) e["view"] = d.view;  // -1: not said
    e["depth"] = d.depth;
    put_extras(e, d.extras);
    depths.push_back(std::move(e));
  }
  j["depths"] = std::move(depths);
  put_extras(j, s.extras);
  return j;
}

Json write(const View& v) {
  Json j = Json::object();
  j["photo"] = v.photo;
  j["side"] = name(v.side);
  if (v.side == ViewSide::Other) j["yaw"] = v.yaw;
  // Written only when set, so files saved before the photo weight existed round-trip unchanged.
  if (v.photo_weight != kDefaultPhotoWeight) j["photo_weight"] = v.photo_weight;
  j["alignment"] = write(v.alignment);
  Json strokes = Json::array();
  for (const Stroke& s : v.strokes) strokes.push_back(write(s));
  j["strokes"] = std::move(strokes);
  Json mask = Json::object();
  mask["source"] = name(v.mask.source);
  Json edits = Json::array();
  for (const MaskEdit& e : v.mask.edits) {
    Json m = Json::object();
    m["mode"] = name(e.mode);
    m["radius"] = e.radius;
    Json pts = Json::array();
    for (const glm::dvec2& p : e.points) pts.push_back(vec(p));
    m["points"] = std::move(pts);
    put_extras(m, e.extras);
    edits.push_back(std::move(m));
  }
  mask["edits"] = std::move(edits);
  put_extras(mask, v.mask.extras);
  j["mask"] = std::move(mask);
  put_extras(j, v.extras);
  return j;
}

/// The described keys of a group (param_schema.h) in table order; irrelevant ones (bounds'
/// margin in explicit mode) and omit_default ones at their default are left out.
void put_fields(Json& j, std::span<const ParamDesc> descs, const void* object) {
  for (const ParamDesc& d : descs) {
    if (!relevant_in(d, descs, object)) continue;
    const ParamValue v = get_bound(d, object);
    if (d.omit_default && v == d.default_value) continue;
    const std::string key(d.name);
    switch (d.type) {
      case ParamType::Int: j[key] = static_cast<std::int64_t>(std::get<double>(v)); break;
      case ParamType::Float: j[key] = std::get<double>(v); break;
      case ParamType::Bool: j[key] = std::get<bool>(v); break;
      case ParamType::Enum:
      case ParamType::String:
      case ParamType::Path: j[key] = std::get<std::string>(v); break;
      default: j[key] = std::get<std::vector<double>>(v); break;
    }
  }
}

template <class T>
Json write_group(std::string_view group, const T& object) {
  Json j = Json::object();
  put_fields(j, find_group(group)->params, &object);
  put_extras(j, object.extras);
  return j;
}

Json write(const Surface& s) {
  Json j = Json::object();
  Json refs = Json::array();
  for (const StrokeRef& r : s.strokes) {
    Json e = Json::object();
    e["view"] = r.view;
    e["stroke"] = r.stroke;
    put_extras(e, r.extras);
    refs.push_back(std::move(e));
  }
  j["strokes"] = std::move(refs);
  j["samples"] = s.samples;
  put_extras(j, s.extras);
  return j;
}

Json write(const Template& t) {
  Json j = Json::object();
  j["name"] = t.name;
  Json x = Json::object();
  x["translate"] = vec(t.transform.translate);
  x["rotate"] = vec(t.transform.rotate);
  x["scale"] = vec(t.transform.scale);
  put_extras(x, t.transform.extras);
  j["transform"] = std::move(x);
  j["params"] = params(t.params);
  put_extras(j, t.extras);
  return j;
}

Json write(const Head& h) {
  Json j = Json::object();
  j["kind"] = name(h.kind);
  if (h.kind == HeadKind::Mesh) {
    j["mesh"] = h.mesh;
    Json s = Json::object();
    if (!h.scalp.vertices.empty()) s["vertices"] = h.scalp.vertices;
    if (h.scalp.uv_range) s["uv_range"] = vec(*h.scalp.uv_range);
    put_extras(s, h.scalp.extras);
    j["scalp"] = std::move(s);
  }
  put_extras(j, h.extras);
  return j;
}

Json write(const VolumeEdit& e) {
  Json j = Json::object();
  j["op"] = name(e.op);
  if (e.op == VolumeOp::SelectBox || e.op == VolumeOp::SelectSphere) j["mode"] = name(e.mode);
  if (e.op == VolumeOp::Unselect && e.shape != RegionShape::None) j["shape"] = name(e.shape);
  if (e.shape == RegionShape::Box) {
    j["min"] = vec(e.min);
    j["max"] = vec(e.max);
  } else if (e.shape == RegionShape::Sphere) {
    j["center"] = vec(e.center);
    j["radius"] = e.radius;
  }
  put_extras(j, e.extras);
  return j;
}

Json write(const Volume& v) {
  Json j = Json::object();
  put_fields(j, find_group("volume")->params, &v);
  j["bounds"] = write_group("volume.bounds", v.bounds);
  j["hull"] = write_group("volume.hull", v.hull);
  Json edits = Json::array();
  for (const VolumeEdit& e : v.edits) edits.push_back(write(e));
  j["edits"] = std::move(edits);
  put_extras(j, v.extras);
  return j;
}

Json write(const Parameters& p) {
  Json j = Json::object();
  j["sketch"] = write_group("parameters.sketch", p.sketch);
  j["imaging"] = write_group("parameters.imaging", p.imaging);
  j["field"] = write_group("parameters.field", p.field);
  j["growth"] = write_group("parameters.growth", p.growth);
  Json r = Json::object();
  r["key_light"] = write_group("parameters.render.key_light", p.render.key_light);
  r["fill_light"] = write_group("parameters.render.fill_light", p.render.fill_light);
  put_fields(r, find_group("parameters.render")->params, &p.render);
  put_extras(r, p.render.extras);
  j["render"] = std::move(r);
  put_extras(j, p.extras);
  return j;
}

Json write(const Selection& sel) {
  Json js = Json::object();
  js["kind"] = name(sel.kind);
  if (sel.kind == SelectionKind::Box) {
    js["min"] = vec(sel.min);
    js["max"] = vec(sel.max);
  } else if (sel.kind == SelectionKind::Sphere) {
    js["center"] = vec(sel.center);
    js["radius"] = sel.radius;
  } else if (sel.kind == SelectionKind::Strands) {
    js["strands"] = sel.strands;
  }
  const bool screen = sel.kind == SelectionKind::ScreenRect ||
                      sel.kind == SelectionKind::ScreenLasso ||
                      sel.kind == SelectionKind::ScreenCircle;
  if (screen) {
    Json m = Json::array();
    for (double e : sel.view_projection) m.push_back(e);
    js["view_projection"] = std::move(m);
    js["viewport"] = vec(sel.viewport);
  }
  if (sel.kind == SelectionKind::ScreenRect) {
    js["rect"] = vec(sel.rect);
  } else if (sel.kind == SelectionKind::ScreenLasso) {
    Json poly = Json::array();
    for (const glm::dvec2& p : sel.polygon) poly.push_back(vec(p));
    js["polygon"] = std::move(poly);
  } else if (sel.kind == SelectionKind::ScreenCircle) {
    js["center"] = vec(sel.pixel_center);
    js["radius"] = sel.radius;
  } else if (sel.kind == SelectionKind::UvRect) {
    js["uv_min"] = vec(sel.uv_min);
    js["uv_max"] = vec(sel.uv_max);
  } else if (sel.kind == SelectionKind::UvCircle) {
    js["uv_center"] = vec(sel.uv_center);
    js["uv_radius"] = sel.uv_radius;
  }
  if (sel.test) js["test"] = name(*sel.test);
  js["invert"] = sel.invert;
  put_extras(js, sel.extras);
  return js;
}

Json write(const StylingStep& s) {
  Json j = Json::object();
  j["tool"] = s.tool;
  j["params"] = params(s.params);
  if (s.seed) j["seed"] = *s.seed;
  // Written only when set, so files without them round-trip unchanged.
  if (!s.name.empty()) j["name"] = s.name;
  if (!s.enabled) j["enabled"] = false;
  j["selection"] = write(s.selection);
  put_extras(j, s.extras);
  return j;
}

Json write(const Tie& t) {
  Json j = Json::object();
  j["center"] = vec(t.center);
  j["normal"] = vec(t.normal);
  j["radius"] = t.radius;
  j["region"] = write(t.region);
  put_extras(j, t.extras);
  return j;
}

Json write(const Document& d) {
  Json j = Json::object();
  j["format"] = std::string(kFormatName);
  j["version"] = fmt::format("{}.{}", kFormatMajor, kFormatMinor);
  j["name"] = d.name;
  j["head"] = write(d.head);
  Json views = Json::array();
  for (const View& v : d.views) views.push_back(write(v));
  j["views"] = std::move(views);
  Json surfaces = Json::array();
  for (const Surface& s : d.surfaces) surfaces.push_back(write(s));
  j["surfaces"] = std::move(surfaces);
  Json templates = Json::array();
  for (const Template& t : d.templates) templates.push_back(write(t));
  j["templates"] = std::move(templates);
  j["volume"] = write(d.volume);
  j["parameters"] = write(d.parameters);
  Json seeds = Json::object();
  seeds["project"] = d.seeds.project;
  if (d.seeds.growth) seeds["growth"] = *d.seeds.growth;
  put_extras(seeds, d.seeds.extras);
  j["seeds"] = std::move(seeds);
  Json styling = Json::array();
  for (const StylingStep& s : d.styling) styling.push_back(write(s));
  j["styling"] = std::move(styling);
  if (!d.ties.empty()) {  // only when there are any, so files without ties round-trip unchanged
    Json ties = Json::array();
    for (const Tie& t : d.ties) ties.push_back(write(t));
    j["ties"] = std::move(ties);
  }
  put_extras(j, d.extras);
  return j;
}

bool is_scalar(const Json& j) { return !j.is_array() && !j.is_object(); }

/// Like nlohmann's dump(2), except that arrays of scalars stay on one line ([x, y] points would
/// otherwise take four lines each).
void pretty(const Json& j, int indent, std::string& out) {
  const std::string pad(indent, ' ');
  const std::string inner(indent + 2, ' ');
  if (j.is_object()) {
    if (j.empty()) { out += "{}"; return; }
    out += "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += inner + Json(it.key()).dump() + ": ";
      pretty(it.value(), indent + 2, out);
    }
    out += "\n" + pad + "}";
  } else if (j.is_array()) {
    if (j.empty()) { out += "[]"; return; }
    if (std::all_of(j.begin(), j.end(), is_scalar)) {
      out += "[";
      for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i) out += ",\n";
      out += inner;
      pretty(j[i], indent + 2, out);
    }
    out += "\n" + pad + "]";
  } else {
    out += j.dump(-1, ' ', /*ensure_ascii=*/false, Json::error_handler_t::replace);
  }
}

std::string errno_text(int e) { return std::strerror(e); }

/// write() until done (it may write less than asked).
bool write_all(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

bool fsync_dir(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  return ok;
}

/// Writes `data` to a new file `path` (which must not exist) and fsyncs it.
Status write_new_file(const std::filesystem::path& path, std::string_view data) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return io_error(fmt::format("cannot create {}: {}", path.string(), errno_text(errno)));
  const bool ok = write_all(fd, data) && ::fsync(fd) == 0;
  const int e = errno;
  if (::close(fd) != 0 || !ok) {
    ::unlink(path.c_str());
    return io_error(fmt::format("cannot write {}: {}", path.string(), errno_text(ok ? errno : e)));
  }
  return {};
}

/// The previous file, kept as NAME.bak: a hard link made under a temporary name and renamed
/// over the old backup, so the backup is never half-written and the target is never touched.
Status keep_backup(const std::filesystem::path& target, const std::filesystem::path& tmp_name) {
  const std::filesystem::path bak = target.string() + ".bak";
  if (::link(target.c_str(), tmp_name.c_str()) != 0) {
    // Filesystems without hard links: copy instead.
    std::error_code ec;
    std::filesystem::copy_file(target, tmp_name, ec);
    if (ec)
      return io_error(fmt::format("cannot keep the previous file as {}: {}", bak.string(),
                                  ec.message()));
  }
  if (::rename(tmp_name.c_str(), bak.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp_name.c_str());
    return io_error(fmt::format("cannot keep the previous file as {}: {} (remove or rename "
                                "what is there)", bak.string(), errno_text(e)));
  }
  return {};
}

}  // namespace

std::string to_json(const Document& doc) {
  std::string out;
  pretty(write(doc), 0, out);
  out += '\n';
  return out;
}

Status save_project(const Document& doc, const std::filesystem::path& path_in) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // Saving through a symbolic link replaces the file it points to, not the link.
  fs::path path = path_in;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    path = fs::weakly_canonical(path, ec);
    if (ec)
      return io_error(fmt::format("{}: cannot follow the link: {}", path_in.string(), ec.message()));
  }
  ec.clear();

  const fs::path dir = path.parent_path();
  const auto st = fs::status(path, ec);
  const bool exists = fs::exists(st);
  if (exists && !fs::is_regular_file(st))
    return io_error(fmt::format("{}: cannot save over something that is not a file (a folder?): "
                                "choose another name", path.string()));
  if (!dir.empty() && !fs::is_directory(dir, ec))
    return io_error(fmt::format("{}: cannot save: the folder {} does not exist; create it or "
                                "choose another folder", path.string(), dir.string()));

  // Unique temporary names in the same folder (rename is atomic only within one filesystem).
  std::random_device rd;
  const std::string tag = fmt::format(".{}.{:08x}", ::getpid(), rd());
  const fs::path tmp = path.string() + tag + ".tmp";
  const fs::path bak_tmp = path.string() + tag + ".bak.tmp";

  if (auto s = write_new_file(tmp, to_json(doc)); !s) return std::move(s.error().prepend(path.string()));
  if (exists) {
    if (auto s = keep_backup(path, bak_tmp); !s) {
      ::unlink(tmp.c_str());
      return std::move(s.error().prepend(path.string()));
    }
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    return io_error(fmt::format("{}: cannot replace the file: {}", path.string(), errno_text(e)));
  }
  // Make the rename itself durable; the data is already synced, so a failure here is reported
  // but the new file is in place.
  if (!fsync_dir(dir))
    return io_error(fmt::format("{}: saved, but syncing the folder failed: {}", path.string(),
                                errno_text(errno)));
  return {};
}

}  // namespace coif::project
