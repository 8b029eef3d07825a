#include "coif/surfaces/templates.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "coif/core/json_depth.h"
#include "coif/io/atomic_file.h"
#include "coif/sketch/spline.h"

#ifndef COIF_TEMPLATE_DIR
#define COIF_TEMPLATE_DIR ""
#endif

namespace coif::surfaces {
namespace {

using glm::dvec3;
using Json = nlohmann::json;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::uint64_t kMaxTemplateBytes = 64ull << 20;

std::string type_name(const project::ParamValue& v) {
  switch (v.index()) {
    case 0: return "a boolean";
    case 1: return "a number";
    case 2: return "a string";
    default: return fmt::format("an array of {} numbers", std::get<3>(v).size());
  }
}

// Typed, range-checked access to the merged params of one template.
class ParamReader {
 public:
  ParamReader(const project::Params& p, std::string where) : p_(p), where_(std::move(where)) {}

  Result<double> number(const std::string& key, double lo, double hi) const {
    auto it = p_.find(key);
    if (it == p_.end() || it->second.index() != 1)
      return bad_input(fmt::format("{}.params.{}: expected a number", where_, key));
    const double v = std::get<1>(it->second);
    if (!(v >= lo && v <= hi))
      return bad_input(fmt::format("{}.params.{}: expected a number from {} to {}, found {}",
                                   where_, key, lo, hi, v));
    return v;
  }
  Result<int> count(const std::string& key) const {
    auto v = number(key, 2, 512);
    if (!v) return v.error();
    return static_cast<int>(std::lround(*v));
  }
  Result<std::vector<double>> array(const std::string& key, std::size_t min_n, std::size_t multiple,
                                    double lo = -1e5, double hi = 1e5) const {
    auto it = p_.find(key);
    if (it == p_.end() || it->second.index() != 3)
      return bad_input(fmt::format("{}.params.{}: expected an array of numbers", where_, key));
    const auto& a = std::get<3>(it->second);
    if (a.size() < min_n || a.size() % multiple != 0)
      return bad_input(fmt::format("{}.params.{}: expected {} numbers{}, found {}", where_, key,
                                   min_n, multiple > 1 ? fmt::format(" or more, a multiple of {}",
                                                                     multiple) : "",
                                   a.size()));
    for (double x : a)
      if (!(x >= lo && x <= hi))
        return bad_input(fmt::format("{}.params.{}: expected numbers from {} to {}, found {}",
                                     where_, key, lo, hi, x));
    return a;
  }
  Result<dvec3> vec3(const std::string& key, double lo = -1e5, double hi = 1e5) const {
    auto a = array(key, 3, 3, lo, hi);
    if (!a) return a.error();
    if (a->size() != 3)
      return bad_input(fmt::format("{}.params.{}: expected [x, y, z]", where_, key));
    return dvec3{(*a)[0], (*a)[1], (*a)[2]};
  }
  Result<std::array<double, 2>> pair(const std::string& key, double lo, double hi) const {
    auto a = array(key, 2, 2, lo, hi);
    if (!a) return a.error();
    if (a->size() != 2) return bad_input(fmt::format("{}.params.{}: expected [a, b]", where_, key));
    return std::array<double, 2>{(*a)[0], (*a)[1]};
  }
  const std::string& where() const { return where_; }

 private:
  const project::Params& p_;
  std::string where_;
};

#define COIF_GET(var, expr)          \
  auto var##_r = (expr);             \
  if (!var##_r) return var##_r.error(); \
  const auto var = *var##_r

// A rows x columns grid P(s, w), s along the flow; flow = dP/ds by central differences on the
// grid (one-sided at the ends), falling back to a finer difference where the grid degenerates.
Result<GuideSurface> grid_surface(int rows, int cols, const std::function<dvec3(double, double)>& P,
                                  const std::string& where, bool closed_columns = false) {
  GuideSurface g;
  g.name = where;
  g.rows = rows;
  g.columns = cols;
  g.vertices.resize(static_cast<std::size_t>(rows) * cols);
  g.flow.resize(g.vertices.size());
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double s = double(r) / (rows - 1), w = double(c) / (cols - 1);
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      g.vertices[i] = P(s, w);
      const double h = 1e-4;
      const double s0 = std::max(0.0, s - h), s1 = std::min(1.0, s + h);
      const dvec3 d = P(s1, w) - P(s0, w);
      const double len = glm::length(d);
      if (!(len > 1e-12))
        return bad_input(fmt::format("{}: the surface has no flow direction at row {}, column {} "
                                     "(its rows collapse to a point); change the params",
                                     where, r, c));
      g.flow[i] = d / len;
    }
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < cols; ++c) {
      const int v00 = r * cols + c, v01 = v00 + 1, v10 = v00 + cols, v11 = v10 + 1;
      auto area = [&](int a, int b, int d) {
        return glm::length(glm::cross(g.vertices[b] - g.vertices[a], g.vertices[d] - g.vertices[a]));
      };
      if (area(v00, v10, v11) > 1e-12) g.triangles.push_back({v00, v10, v11});
      if (area(v00, v11, v01) > 1e-12) g.triangles.push_back({v00, v11, v01});
    }
  (void)closed_columns;
  for (const auto& p : g.vertices)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return bad_input(fmt::format("{}: the params give non-finite vertices", where));
  return g;
}

sketch::CubicSpline<dvec3> curve_through(const std::vector<dvec3>& pts) {
  return sketch::catmull_rom<dvec3>(pts);
}

Result<GuideSurface> gen_ellipsoid(const ParamReader& p) {
  COIF_GET(center, p.vec3("center"));
  COIF_GET(radii, p.vec3("radii", 0.1, 1000));
  COIF_GET(polar, p.pair("polar", 0, 180));
  COIF_GET(az, p.pair("azimuth", -360, 360));
  COIF_GET(rows, p.count("rows"));
  COIF_GET(cols, p.count("columns"));
  if (!(polar[1] > polar[0]))
    return bad_input(fmt::format("{}.params.polar: expected [top, bottom] with top < bottom",
                                 p.where()));
  return grid_surface(rows, cols, [=](double s, double w) {
    const double th = (polar[0] + s * (polar[1] - polar[0])) * kDeg;
    const double ph = (az[0] + w * (az[1] - az[0])) * kDeg;
    return center + dvec3{radii.x * std::sin(th) * std::sin(ph), radii.y * std::cos(th),
                          radii.z * std::sin(th) * std::cos(ph)};
  }, p.where());
}

Result<GuideSurface> gen_plane(const ParamReader& p) {
  COIF_GET(center, p.vec3("center"));
  COIF_GET(radius, p.pair("radius", 0, 1000));
  COIF_GET(angle, p.pair("angle", -360, 360));
  COIF_GET(rows, p.count("rows"));
  COIF_GET(cols, p.count("columns"));
  if (!(radius[1] > radius[0]))
    return bad_input(fmt::format("{}.params.radius: expected [inner, outer] with inner < outer",
                                 p.where()));
  return grid_surface(rows, cols, [=](double s, double w) {
    const double r = radius[0] + s * (radius[1] - radius[0]);
    const double a = (angle[0] + w * (angle[1] - angle[0])) * kDeg;
    return center + dvec3{0.0, r * std::sin(a), r * std::cos(a)};
  }, p.where());
}

Result<GuideSurface> gen_sheet(const ParamReader& p) {
  COIF_GET(center, p.vec3("center"));
  COIF_GET(profile, p.array("profile", 4, 2));
  COIF_GET(az, p.pair("azimuth", -360, 360));
  COIF_GET(sweep, p.number("sweep", -180, 180));
  COIF_GET(slant, p.number("slant", -100, 100));
  COIF_GET(rows, p.count("rows"));
  COIF_GET(cols, p.count("columns"));
  std::vector<dvec3> pts;
  for (std::size_t i = 0; i + 1 < profile.size(); i += 2) {
    if (!pts.empty() && glm::length(dvec3{profile[i], profile[i + 1], 0} - pts.back()) < 1e-6)
      return bad_input(fmt::format("{}.params.profile: points {} and {} coincide", p.where(),
                                   i / 2 - 1, i / 2));
    pts.push_back({profile[i], profile[i + 1], 0});
  }
  const auto curve = curve_through(pts);
  const auto arc = sketch::sample_by_arc_length(curve, 1025);
  return grid_surface(rows, cols, [=](double s, double w) {
    // Arc-length parameter along the profile, linear between the table's samples.
    const double f = s * 1024.0;
    const std::size_t k = std::min<std::size_t>(1023, static_cast<std::size_t>(f));
    const dvec3 q = arc.points[k] + (f - double(k)) * (arc.points[k + 1] - arc.points[k]);
    const double ph = (az[0] + w * (az[1] - az[0]) + s * sweep) * kDeg;
    const double y = q.y + s * slant * (w - 0.5);
    return center + dvec3{q.x * std::sin(ph), y, q.x * std::cos(ph)};
  }, p.where());
}

Result<GuideSurface> gen_tube(const ParamReader& p) {
  COIF_GET(root, p.vec3("root"));
  COIF_GET(path, p.array("path", 6, 3));
  COIF_GET(radius, p.pair("radius", 0.01, 1000));
  COIF_GET(rows, p.count("rows"));
  COIF_GET(cols, p.count("columns"));
  std::vector<dvec3> pts;
  for (std::size_t i = 0; i + 2 < path.size(); i += 3) {
    const dvec3 q = root + dvec3{path[i], path[i + 1], path[i + 2]};
    if (!pts.empty() && glm::length(q - pts.back()) < 1e-6)
      return bad_input(fmt::format("{}.params.path: points {} and {} coincide", p.where(),
                                   i / 3 - 1, i / 3));
    pts.push_back(q);
  }
  const auto curve = curve_through(pts);
  const auto arc = sketch::sample_by_arc_length(curve, 513);
  // Rotation-minimising frames along the axis (double reflection, Wang et al. 2008), so the tube
  // does not twist.
  std::vector<dvec3> nrm(arc.points.size()), bin(arc.points.size());
  {
    const dvec3 t0 = arc.tangents[0];
    dvec3 ref = std::abs(t0.y) < 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
    nrm[0] = glm::normalize(glm::cross(glm::cross(t0, ref), t0));
    for (std::size_t i = 0; i + 1 < arc.points.size(); ++i) {
      const dvec3 v1 = arc.points[i + 1] - arc.points[i];
      const double c1 = glm::dot(v1, v1);
      if (c1 <= 0) { nrm[i + 1] = nrm[i]; continue; }
      const dvec3 rl = nrm[i] - (2.0 / c1) * glm::dot(v1, nrm[i]) * v1;
      const dvec3 tl = arc.tangents[i] - (2.0 / c1) * glm::dot(v1, arc.tangents[i]) * v1;
      const dvec3 v2 = arc.tangents[i + 1] - tl;
      const double c2 = glm::dot(v2, v2);
      nrm[i + 1] = c2 > 0 ? rl - (2.0 / c2) * glm::dot(v2, rl) * v2 : rl;
    }
    for (std::size_t i = 0; i < arc.points.size(); ++i)
      bin[i] = glm::cross(arc.tangents[i], nrm[i]);
  }
  return grid_surface(rows, cols, [=](double s, double w) {
    const double f = s * 512.0;
    const std::size_t k = std::min<std::size_t>(511, static_cast<std::size_t>(f));
    const double a = f - double(k);
    const dvec3 c = arc.points[k] + a * (arc.points[k + 1] - arc.points[k]);
    const dvec3 n = glm::normalize((1 - a) * nrm[k] + a * nrm[k + 1]);
    const dvec3 b = glm::normalize((1 - a) * bin[k] + a * bin[k + 1]);
    const double r = radius[0] + s * (radius[1] - radius[0]);
    const double ang = 2.0 * std::numbers::pi * w;
    return c + r * (std::cos(ang) * n + std::sin(ang) * b);
  }, p.where(), true);
}

Result<GuideSurface> gen_mesh(const ParamReader& p) {
  COIF_GET(v, p.array("vertices", 9, 3));
  COIF_GET(t, p.array("triangles", 3, 3, 0, 1e9));
  COIF_GET(f, p.array("flow", 9, 3));
  GuideSurface s;
  s.name = p.where();
  for (std::size_t i = 0; i + 2 < v.size(); i += 3) s.vertices.push_back({v[i], v[i + 1], v[i + 2]});
  for (std::size_t i = 0; i + 2 < f.size(); i += 3) {
    dvec3 g{f[i], f[i + 1], f[i + 2]};
    const double len = glm::length(g);
    if (!(len > 0))
      return bad_input(fmt::format("{}.params.flow: vector {} is zero", p.where(), i / 3));
    s.flow.push_back(g / len);
  }
  for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
    for (int k = 0; k < 3; ++k)
      if (t[i + k] != std::floor(t[i + k]))
        return bad_input(fmt::format("{}.params.triangles: expected integer indices", p.where()));
    s.triangles.push_back({int(t[i]), int(t[i + 1]), int(t[i + 2])});
  }
  auto ok = check_surface(s);
  if (!ok) return ok.error();
  return s;
}

Result<project::ParamValue> json_param(const Json& j, const std::string& where) {
  if (j.is_boolean()) return project::ParamValue(j.get<bool>());
  if (j.is_number()) return project::ParamValue(j.get<double>());
  if (j.is_string()) return project::ParamValue(j.get<std::string>());
  if (j.is_array()) {
    std::vector<double> a;
    for (const auto& x : j) {
      if (!x.is_number())
        return bad_input(fmt::format("{}: expected an array of numbers", where));
      a.push_back(x.get<double>());
    }
    return project::ParamValue(std::move(a));
  }
  return bad_input(fmt::format("{}: expected a number, boolean, string or array of numbers",
                               where));
}

}  // namespace

Result<TemplateDefinition> parse_template(std::string_view text, std::string_view source) {
  if (const JsonDepth d = scan_json_depth(text); d.too_deep())
    return bad_input(fmt::format("{}: {}", source,
                                 json_depth_message(d, "a template", 3,
                                                    "the file is corrupt; restore it")));
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    // Not only parse_error: a number beyond a double (1e999) is out_of_range, which escaped
    // here and terminated the program (found by fuzz_template).
    return bad_input(fmt::format("{}: not valid JSON ({})", source, e.what()));
  }
  auto str = [&](const char* key, bool required, std::string& out) -> Status {
    if (!j.contains(key)) {
      if (required) return bad_input(fmt::format("{}: {}: missing; expected a string", source, key));
      return {};
    }
    if (!j[key].is_string())
      return bad_input(fmt::format("{}: {}: expected a string", source, key));
    out = j[key].get<std::string>();
    return {};
  };
  if (!j.is_object()) return bad_input(fmt::format("{}: expected a JSON object", source));
  std::string format, version;
  COIF_TRY(str("format", true, format));
  if (format != kTemplateFormat)
    return bad_input(fmt::format("{}: format: expected \"{}\", found \"{}\"", source,
                                 kTemplateFormat, format));
  COIF_TRY(str("version", true, version));
  if (version.rfind("1.", 0) != 0)
    return bad_input(fmt::format("{}: version: this build reads templates 1.x, found \"{}\"",
                                 source, version));
  TemplateDefinition d;
  COIF_TRY(str("name", true, d.name));
  COIF_TRY(str("description", false, d.description));
  COIF_TRY(str("generator", true, d.generator));
  if (j.contains("tie")) {
    const Json& t = j["tie"];
    auto vec3 = [&](const char* key, glm::dvec3& out) -> bool {
      if (!t.contains(key) || !t[key].is_array() || t[key].size() != 3) return false;
      for (int k = 0; k < 3; ++k) {
        if (!t[key][std::size_t(k)].is_number()) return false;
        out[k] = t[key][std::size_t(k)].get<double>();
      }
      return true;
    };
    project::Tie tie;
    if (!t.is_object() || !vec3("center", tie.center) || !vec3("normal", tie.normal) ||
        !t.contains("radius") || !t["radius"].is_number() || !(t["radius"].get<double>() > 0.0))
      return bad_input(fmt::format("{}: tie: expected {{\"center\": [x, y, z], \"normal\": [x, y, z], "
                                   "\"radius\": r > 0}} in cm", source));
    tie.radius = t["radius"].get<double>();
    d.tie = tie;
  }
  if (j.contains("params")) {
    if (!j["params"].is_object())
      return bad_input(fmt::format("{}: params: expected an object", source));
    for (const auto& [k, v] : j["params"].items()) {
      auto pv = json_param(v, fmt::format("{}: params.{}", source, k));
      if (!pv) return pv.error();
      d.params[k] = std::move(*pv);
    }
  }
  return d;
}

Result<TemplateDefinition> read_template_file(const std::filesystem::path& path) {
  auto bytes = io::read_file(path, kMaxTemplateBytes);
  if (!bytes) return bytes.error();
  auto d = parse_template(std::string_view(reinterpret_cast<const char*>(bytes->data()),
                                           bytes->size()),
                          path.string());
  if (d) d->file = path;
  return d;
}

std::filesystem::path builtin_template_dir() { return COIF_TEMPLATE_DIR; }

TemplateLibrary default_template_library(const std::filesystem::path& project_dir) {
  TemplateLibrary lib;
  if (!project_dir.empty()) lib.folders.push_back(project_dir / "templates");
  if (const char* env = std::getenv("COIF_TEMPLATE_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':'))
      if (!item.empty()) lib.folders.push_back(item);
  }
  if (!builtin_template_dir().empty()) lib.folders.push_back(builtin_template_dir());
  return lib;
}

std::vector<std::string> TemplateLibrary::names() const {
  std::set<std::string> out;
  for (const auto& f : folders) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(f, ec))
      if (e.path().extension() == ".json") out.insert(e.path().stem().string());
  }
  return {out.begin(), out.end()};
}

Result<TemplateDefinition> TemplateLibrary::find(std::string_view name) const {
  const bool plain = !name.empty() && name.find_first_of("/\\.") == std::string_view::npos;
  if (plain)
    for (const auto& f : folders) {
      const auto p = f / (std::string(name) + ".json");
      std::error_code ec;
      if (std::filesystem::is_regular_file(p, ec)) return read_template_file(p);
    }
  std::string where;
  for (const auto& f : folders) where += (where.empty() ? "" : ", ") + f.string();
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  return not_found(fmt::format("no template named \"{}\" in {}; known templates: {}", name,
                               where.empty() ? "(no folders)" : where,
                               known.empty() ? "none" : known));
}

Result<GuideSurface> generate_template(const TemplateDefinition& def,
                                       const project::Params& overrides, std::string_view where) {
  project::Params merged = def.params;
  for (const auto& [k, v] : overrides) {
    auto it = merged.find(k);
    if (it == merged.end()) {
      std::string known;
      for (const auto& [kk, vv] : def.params) known += (known.empty() ? "" : ", ") + kk;
      return bad_input(fmt::format("{}.params.{}: template \"{}\" has no such parameter; its "
                                   "parameters are: {}",
                                   where, k, def.name, known));
    }
    const bool same = it->second.index() == v.index() &&
                      (v.index() != 3 || std::get<3>(v).size() == std::get<3>(it->second).size());
    if (!same)
      return bad_input(fmt::format("{}.params.{}: expected {} like the template's, found {}",
                                   where, k, type_name(it->second), type_name(v)));
    it->second = v;
  }
  const ParamReader p(merged, std::string(where));
  Result<GuideSurface> s = bad_input("");
  if (def.generator == "ellipsoid") s = gen_ellipsoid(p);
  else if (def.generator == "plane") s = gen_plane(p);
  else if (def.generator == "sheet") s = gen_sheet(p);
  else if (def.generator == "tube") s = gen_tube(p);
  else if (def.generator == "mesh") s = gen_mesh(p);
  else
    return bad_input(fmt::format("{}: template \"{}\" ({}) has the unknown generator \"{}\"; "
                                 "expected ellipsoid, plane, sheet, tube or mesh",
                                 where, def.name, def.file.string(), def.generator));
  if (s) s->name = fmt::format("{} ({})", where, def.name);
  return s;
}

Result<GuideSurface> place_template(const TemplateDefinition& def, const project::Template& t,
                                    std::string_view where) {
  auto s = generate_template(def, t.params, where);
  if (!s) return s;
  for (int k = 0; k < 3; ++k)
    if (!(t.transform.scale[k] > 0))
      return bad_input(fmt::format("{}.transform.scale: expected 3 numbers > 0", where));
  GuideSurface out = transformed(*s, placement_matrix(t.transform));
  out.name = s->name;
  return out;
}

Status save_template(const GuideSurface& s, std::string_view name, std::string_view description,
                     const std::filesystem::path& path) {
  COIF_TRY(check_surface(s));
  if (s.vertices.empty() || s.triangles.empty())
    return bad_input(fmt::format("{}: an empty surface cannot be saved as a template", s.name));
  Json j;
  j["format"] = kTemplateFormat;
  j["version"] = "1.0";
  j["name"] = name;
  j["description"] = description;
  j["generator"] = "mesh";
  std::vector<double> v, f, t;
  for (const auto& p : s.vertices) v.insert(v.end(), {p.x, p.y, p.z});
  for (const auto& p : s.flow) f.insert(f.end(), {p.x, p.y, p.z});
  for (const auto& p : s.triangles) t.insert(t.end(), {double(p.x), double(p.y), double(p.z)});
  j["params"] = {{"vertices", v}, {"triangles", t}, {"flow", f}};
  const std::string text = j.dump(1) + "\n";
  return io::write_file_atomic(
      path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace coif::surfaces

namespace coif::surfaces {

std::optional<project::Tie> placed_tie(const TemplateDefinition& def, const project::Template& t) {
  if (!def.tie) return std::nullopt;
  const glm::dmat4 m = placement_matrix(t.transform);
  project::Tie out = *def.tie;
  out.center = glm::dvec3(m * glm::dvec4(def.tie->center, 1.0));
  // The hair's direction through the ring is a tangent: it follows the linear part, as flows do.
  out.normal = glm::dvec3(m * glm::dvec4(def.tie->normal, 0.0));
  const glm::dvec3 s = t.transform.scale;
  out.radius = def.tie->radius * (s.x + s.y + s.z) / 3.0;
  return out;
}

}  // namespace coif::surfaces
