// Value checks of a document (ranges, counts, references), in the order the file lists them.
#include "coif/project/validate.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "coif/project/param_schema.h"
#include "limits.h"

namespace coif::project {

std::string Problem::text() const { return path.empty() ? message : path + ": " + message; }

namespace {

std::string key(std::string_view parent, std::string_view k) {
  return parent.empty() ? std::string(k) : std::string(parent) + "." + std::string(k);
}
std::string idx(std::string_view parent, std::size_t i) {
  return std::string(parent) + "[" + std::to_string(i) + "]";
}

// The structural ranges of limits.h, worded and tested as the parameter tables' (one wording).
ParamDesc as_desc(const limits::RealRange& r) {
  ParamDesc d;
  d.min = r.lo;
  d.max = r.hi;
  d.min_open = r.lo_open;
  d.max_open = r.hi_open;
  d.what = r.what;
  d.unit = std::string_view(r.unit).substr(r.unit[0] == ' ' ? 1 : 0);
  return d;
}
std::string range_text(const limits::RealRange& r) {
  return project::range_text(as_desc(r), MessageStyle::Document);
}
bool in_range(double v, const limits::RealRange& r) { return project::in_range(as_desc(r), v); }

class Checker {
 public:
  std::vector<Problem> out;

  void fail(std::string path, std::string message) {
    out.push_back({Severity::Error, ErrorKind::BadInput, std::move(path), std::move(message)});
  }
  bool real(const std::string& path, double v, const limits::RealRange& r) {
    if (in_range(v, r)) return true;
    fail(path, fmt::format("expected {} {}, found {}", r.what, range_text(r), v));
    return false;
  }
  bool integer(const std::string& path, long long v, const limits::IntRange& r) {
    if (v >= r.lo && v <= r.hi) return true;
    fail(path, fmt::format("expected {}, a whole number from {} to {}, found {}", r.what, r.lo,
                           r.hi, v));
    return false;
  }
  template <int N>
  bool vec(const std::string& path, const glm::vec<N, double>& v, const limits::RealRange& r,
           std::string_view shape) {
    bool ok = true;
    for (int i = 0; i < N; ++i) ok = ok && in_range(v[i], r);
    if (ok) return true;
    std::string text = "[";
    for (int i = 0; i < N; ++i) text += fmt::format("{}{}", i ? ", " : "", v[i]);
    fail(path, fmt::format("expected {} with every element {}, found {}]", shape, range_text(r),
                           text));
    return false;
  }
  void box(const std::string& path, const glm::dvec3& lo, const glm::dvec3& hi, bool strict) {
    const bool a = vec(key(path, "min"), lo, limits::kWorld, "[x, y, z]");
    const bool b = vec(key(path, "max"), hi, limits::kWorld, "[x, y, z]");
    if (!a || !b) return;
    for (int i = 0; i < 3; ++i)
      if (strict ? !(lo[i] < hi[i]) : !(lo[i] <= hi[i])) {
        fail(key(path, "max"),
             fmt::format("expected max {} min on every axis, found min [{}, {}, {}] and max "
                         "[{}, {}, {}]; swap the values that are the wrong way round",
                         strict ? ">" : ">=", lo.x, lo.y, lo.z, hi.x, hi.y, hi.z));
        return;
      }
  }
  void sphere(const std::string& path, const glm::dvec3& center, double radius) {
    vec(key(path, "center"), center, limits::kWorld, "[x, y, z]");
    real(key(path, "radius"), radius, limits::kRadius);
  }
  void params(const std::string& path, const Params& params) {
    for (const auto& [name, value] : params) {
      const std::string p = path + "." + name;
      if (const double* d = std::get_if<double>(&value)) {
        if (!std::isfinite(*d)) fail(p, fmt::format("expected a finite number, found {}", *d));
      } else if (const auto* a = std::get_if<std::vector<double>>(&value)) {
        for (std::size_t i = 0; i < a->size(); ++i)
          if (!std::isfinite((*a)[i]))
            fail(idx(p, i), fmt::format("expected a finite number, found {}", (*a)[i]));
      }
    }
  }
};

/// Every relevant described field of a group's struct (param_schema.h), in table order.
void check_fields(Checker& c, const std::string& path, std::span<const ParamDesc> descs,
                  const void* object) {
  for (const ParamDesc& d : descs) {
    if (!relevant_in(d, descs, object)) continue;
    const std::string p = key(path, d.name);
    const ParamValue v = get_bound(d, object);
    if (d.type == ParamType::FloatList) {
      // Count at the list, each element at its index (the element is what to fix).
      const auto& a = std::get<std::vector<double>>(v);
      if (static_cast<int>(a.size()) < d.min_count || static_cast<int>(a.size()) > d.max_count)
        c.fail(p, fmt::format("expected {} to {} {}, found {}", d.min_count, d.max_count, d.items,
                              a.size()));
      ParamDesc element = d;
      element.type = ParamType::Float;
      for (std::size_t i = 0; i < a.size(); ++i)
        if (std::string m = check_value(element, a[i], MessageStyle::Document); !m.empty())
          c.fail(idx(p, i), std::move(m));
      continue;
    }
    if (std::string m = check_value(d, v, MessageStyle::Document); !m.empty()) c.fail(p, std::move(m));
  }
}

void check_group(Checker& c, std::string_view group, const void* object) {
  const ParamGroup* g = find_group(group);
  check_fields(c, std::string(g->path), g->params, object);
}

void check_head(Checker& c, const Head& h) {
  if (h.kind == HeadKind::Canonical) {
    if (!h.mesh.empty())
      c.fail("head.mesh", "a head of kind \"canonical\" takes no mesh; set \"kind\": \"mesh\" "
                          "to use " + h.mesh + ", or clear the mesh");
    return;
  }
  if (h.mesh.empty())
    c.fail("head.mesh", "expected the mesh file's path for a head of kind \"mesh\", found an "
                        "empty string");
  const Scalp& s = h.scalp;
  const bool has_vertices = !s.vertices.empty();
  if (has_vertices == s.uv_range.has_value()) {
    c.fail("head.scalp", has_vertices
        ? "expected either \"vertices\" or \"uv_range\", found both: keep one"
        : "expected either \"vertices\": [i, ...] or \"uv_range\": [u0, v0, u1, v1], found "
          "neither");
  }
  if (has_vertices) {
    if (s.vertices.size() < 3)
      c.fail("head.scalp.vertices", fmt::format("expected at least 3 scalp vertices, found {}",
                                                s.vertices.size()));
    std::set<int> seen;
    for (std::size_t i = 0; i < s.vertices.size(); ++i) {
      if (s.vertices[i] < 0)
        c.fail(idx("head.scalp.vertices", i),
               fmt::format("expected a vertex index >= 0, found {}", s.vertices[i]));
      else if (!seen.insert(s.vertices[i]).second)
        c.fail(idx("head.scalp.vertices", i),
               fmt::format("vertex {} is listed twice; remove the duplicate", s.vertices[i]));
    }
  }
  if (s.uv_range) {
    const glm::dvec4 r = *s.uv_range;
    const bool ok = std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z) &&
                    std::isfinite(r.w) && 0 <= r.x && r.x < r.z && r.z <= 1 && 0 <= r.y &&
                    r.y < r.w && r.w <= 1;
    if (!ok)
      c.fail("head.scalp.uv_range",
             fmt::format("expected [u0, v0, u1, v1] with 0 <= u0 < u1 <= 1 and 0 <= v0 < v1 "
                         "<= 1, found [{}, {}, {}, {}]", r.x, r.y, r.z, r.w));
  }
}

void check_views(Checker& c, const Document& d) {
  const std::size_t nviews = d.views.size();
  for (std::size_t vi = 0; vi < nviews; ++vi) {
    const View& v = d.views[vi];
    const std::string vp = idx("views", vi);
    if (v.photo.empty())
      c.fail(key(vp, "photo"), "expected the photo's path, relative to the project file, found "
                               "an empty string");
    if (v.side == ViewSide::Other) {
      c.real(key(vp, "yaw"), v.yaw, limits::kYaw);
    } else if (v.yaw != 0.0) {
      c.fail(key(vp, "yaw"), fmt::format("yaw is used only with side \"other\", found {} with "
                                         "side \"{}\"; set it to 0 or the side to \"other\"",
                                         v.yaw, to_string(v.side)));
    }
    c.real(key(vp, "photo_weight"), v.photo_weight, limits::kPhotoWeight);
    const std::string ap = key(vp, "alignment");
    c.real(key(ap, "scale"), v.alignment.scale, limits::kScale);
    c.real(key(ap, "rotation"), v.alignment.rotation, limits::kRotation);
    c.vec(key(ap, "translation"), v.alignment.translation, limits::kWorld, "[u, v]");
    const auto& lm = v.alignment.landmarks;
    if (lm.size() == 1 || lm.size() > 4)
      c.fail(key(ap, "landmarks"),
             fmt::format("expected none or 2 to 4 landmark pairs, found {}", lm.size()));
    for (std::size_t i = 0; i < lm.size(); ++i) {
      const std::string lp = idx(key(ap, "landmarks"), i);
      c.vec(key(lp, "photo"), lm[i].photo, limits::kPixel, "[x, y]");
      c.vec(key(lp, "head"), lm[i].head, limits::kWorld, "[u, v]");
    }
    for (std::size_t si = 0; si < v.strokes.size(); ++si) {
      const Stroke& s = v.strokes[si];
      const std::string sp = idx(key(vp, "strokes"), si);
      const std::string pp = key(sp, "points");
      if (s.points.size() < 2 || s.points.size() > limits::kMaxStrokePoints)
        c.fail(pp, fmt::format("expected 2 to {} control points, found {}",
                               limits::kMaxStrokePoints, s.points.size()));
      for (std::size_t pi = 0; pi < s.points.size(); ++pi)
        c.vec(idx(pp, pi), s.points[pi], limits::kPixel, "[x, y]");
      int previous = -1;
      for (std::size_t di = 0; di < s.depths.size(); ++di) {
        const DepthOverride& o = s.depths[di];
        const std::string dp = idx(key(sp, "depths"), di);
        if (o.point < 0 || static_cast<std::size_t>(o.point) >= s.points.size())
          c.fail(key(dp, "point"), fmt::format("expected a control point index from 0 to {}, "
                                               "found {}", static_cast<long>(s.points.size()) - 1, o.point));
        else if (o.point <= previous)
          c.fail(key(dp, "point"), fmt::format("expected overrides sorted by point, one per "
                                               "point, found point {} after point {}",
                                               o.point, previous));
        previous = std::max(previous, o.point);
        if (o.view == -1) {
          // not said: the depth alone decides (DepthOverride)
        } else if (o.view < 0 || static_cast<std::size_t>(o.view) >= nviews)
          c.fail(key(dp, "view"), fmt::format("expected a view index from 0 to {}, found {}",
                                              nviews - 1, o.view));
        else if (static_cast<std::size_t>(o.view) == vi)
          c.fail(key(dp, "view"), fmt::format("expected another view than the stroke's own "
                                              "(depth cannot be seen in view {}), found {}",
                                              vi, o.view));
        c.real(key(dp, "depth"), o.depth, limits::kDepth);
      }
    }
    for (std::size_t ei = 0; ei < v.mask.edits.size(); ++ei) {
      const MaskEdit& e = v.mask.edits[ei];
      const std::string ep = idx(key(key(vp, "mask"), "edits"), ei);
      c.real(key(ep, "radius"), e.radius, limits::kBrushRadius);
      const std::string pp = key(ep, "points");
      if (e.points.empty() || e.points.size() > limits::kMaxMaskEditPoints)
        c.fail(pp, fmt::format("expected 1 to {} brush positions [x, y] in photo pixels, found "
                               "{}; remove the empty stroke", limits::kMaxMaskEditPoints,
                               e.points.size()));
      for (std::size_t pi = 0; pi < e.points.size(); ++pi)
        if (!c.vec(idx(pp, pi), e.points[pi], limits::kPixel, "[x, y]")) break;
    }
  }
}

void check_surfaces(Checker& c, const Document& d) {
  for (std::size_t i = 0; i < d.surfaces.size(); ++i) {
    const Surface& s = d.surfaces[i];
    const std::string sp = idx("surfaces", i);
    if (s.strokes.size() < 2)
      c.fail(key(sp, "strokes"), fmt::format("expected at least 2 strokes to span a surface, "
                                             "found {}", s.strokes.size()));
    std::set<std::pair<int, int>> seen;
    for (std::size_t k = 0; k < s.strokes.size(); ++k) {
      const StrokeRef& r = s.strokes[k];
      const std::string rp = idx(key(sp, "strokes"), k);
      if (r.view < 0 || static_cast<std::size_t>(r.view) >= d.views.size()) {
        c.fail(key(rp, "view"), fmt::format("expected a view index from 0 to {}, found {}",
                                            static_cast<long>(d.views.size()) - 1, r.view));
        continue;
      }
      const std::size_t n = d.views[r.view].strokes.size();
      if (r.stroke < 0 || static_cast<std::size_t>(r.stroke) >= n) {
        c.fail(key(rp, "stroke"), fmt::format("expected a stroke index of view {} from 0 to {}, "
                                              "found {}", r.view, static_cast<long>(n) - 1,
                                              r.stroke));
        continue;
      }
      if (d.views[r.view].strokes[r.stroke].role == StrokeRole::Part) {
        c.fail(rp, fmt::format("stroke {} of view {} is a part line (\"role\": \"part\"), which acts "
                               "on the scalp, not through a surface; remove it from this surface",
                               r.stroke, r.view));
        continue;
      }
      if (!seen.insert({r.view, r.stroke}).second)
        c.fail(rp, fmt::format("stroke {} of view {} is listed twice; remove the duplicate",
                               r.stroke, r.view));
    }
    c.integer(key(sp, "samples"), s.samples, limits::kSurfaceSamples);
  }
}

void check_templates(Checker& c, const Document& d) {
  for (std::size_t i = 0; i < d.templates.size(); ++i) {
    const Template& t = d.templates[i];
    const std::string tp = idx("templates", i);
    if (t.name.empty())
      c.fail(key(tp, "name"), "expected the template's name, e.g. \"bun\", found an empty string");
    const std::string xp = key(tp, "transform");
    c.vec(key(xp, "translate"), t.transform.translate, limits::kWorld, "[x, y, z]");
    c.vec(key(xp, "rotate"), t.transform.rotate, limits::kRotation, "[x, y, z]");
    c.vec(key(xp, "scale"), t.transform.scale, limits::kTemplateScale, "[x, y, z]");
    c.params(key(tp, "params"), t.params);
  }
}

void check_volume(Checker& c, const Volume& v) {
  const std::size_t at_start = c.out.size();
  check_group(c, "volume", &v);
  const bool cell_ok = c.out.size() == at_start;
  const std::size_t before = c.out.size();
  check_group(c, "volume.bounds", &v.bounds);  // margin (auto) or min and max (explicit)
  if (v.bounds.mode == BoundsMode::Explicit && c.out.size() == before) {
    const glm::dvec3 &lo = v.bounds.min, &hi = v.bounds.max;
    for (int i = 0; i < 3; ++i)
      if (!(lo[i] < hi[i])) {
        c.fail("volume.bounds.max",
               fmt::format("expected max > min on every axis, found min [{}, {}, {}] and max "
                           "[{}, {}, {}]; swap the values that are the wrong way round",
                           lo.x, lo.y, lo.z, hi.x, hi.y, hi.z));
        break;
      }
    if (cell_ok && c.out.size() == before) {
      // The grid must fit in memory: refuse absurd resolutions here, with the numbers.
      const glm::dvec3 e = (v.bounds.max - v.bounds.min) / v.cell_size;
      const glm::dvec3 n{std::ceil(e.x), std::ceil(e.y), std::ceil(e.z)};
      const double cells = n.x * n.y * n.z;
      if (cells > static_cast<double>(limits::kMaxCells))
        c.fail("volume.cell_size",
               fmt::format("{} cm cells over the explicit bounds make {}x{}x{} = {:.3g} cells, "
                           "more than the limit of {}; use larger cells or smaller bounds",
                           v.cell_size, n.x, n.y, n.z, cells, limits::kMaxCells));
    }
  }
  check_group(c, "volume.hull", &v.hull);
  for (std::size_t i = 0; i < v.edits.size(); ++i) {
    const VolumeEdit& e = v.edits[i];
    const std::string ep = idx("volume.edits", i);
    const bool select = e.op == VolumeOp::SelectBox || e.op == VolumeOp::SelectSphere;
    if ((e.op == VolumeOp::SelectBox && e.shape != RegionShape::Box) ||
        (e.op == VolumeOp::SelectSphere && e.shape != RegionShape::Sphere) ||
        (!select && e.op != VolumeOp::Unselect && e.shape != RegionShape::None)) {
      c.fail(ep, fmt::format("op \"{}\" does not take the shape \"{}\"", to_string(e.op),
                             to_string(e.shape)));
      continue;
    }
    if (e.shape == RegionShape::Box) c.box(ep, e.min, e.max, false);
    if (e.shape == RegionShape::Sphere) c.sphere(ep, e.center, e.radius);
  }
}

void check_parameters(Checker& c, const Parameters& p) {
  check_group(c, "parameters.sketch", &p.sketch);
  check_group(c, "parameters.imaging", &p.imaging);
  check_group(c, "parameters.field", &p.field);
  check_group(c, "parameters.growth", &p.growth);
  check_group(c, "parameters.render.key_light", &p.render.key_light);
  check_group(c, "parameters.render.fill_light", &p.render.fill_light);
  check_group(c, "parameters.render", &p.render);
}

/// The screen and uv kinds of a selection (box, sphere and strands are checked by the caller).
void check_selection(Checker& c, const std::string& selp, const Selection& sel) {
  const bool screen = sel.kind == SelectionKind::ScreenRect ||
                      sel.kind == SelectionKind::ScreenLasso ||
                      sel.kind == SelectionKind::ScreenCircle;
  const bool uv = sel.kind == SelectionKind::UvRect || sel.kind == SelectionKind::UvCircle;
  if (screen) {
    for (std::size_t k = 0; k < sel.view_projection.size(); ++k)
      if (!std::isfinite(sel.view_projection[k])) {
        c.fail(idx(key(selp, "view_projection"), k),
               fmt::format("expected a finite number (16 numbers, column-major), found {}",
                           sel.view_projection[k]));
        break;
      }
    // A last row of zeros puts every point at clip.w = 0: nothing could ever be selected.
    const auto& m = sel.view_projection;
    if (m[3] == 0.0 && m[7] == 0.0 && m[11] == 0.0 && m[15] == 0.0)
      c.fail(key(selp, "view_projection"),
             "expected a view-projection matrix whose last row (elements 3, 7, 11, 15 in "
             "column-major order) is not all zero; store the view's world-to-clip matrix");
    c.vec(key(selp, "viewport"), sel.viewport, limits::kViewport, "[w, h]");
  }
  switch (sel.kind) {
    case SelectionKind::ScreenRect: {
      if (!c.vec(key(selp, "rect"), sel.rect, limits::kPixel, "[x0, y0, x1, y1]")) break;
      if (!(sel.rect.x < sel.rect.z) || !(sel.rect.y < sel.rect.w))
        c.fail(key(selp, "rect"),
               fmt::format("expected x0 < x1 and y0 < y1, found [{}, {}, {}, {}]; swap the "
                           "corners that are the wrong way round",
                           sel.rect.x, sel.rect.y, sel.rect.z, sel.rect.w));
      break;
    }
    case SelectionKind::ScreenLasso:
      if (sel.polygon.size() < 3) {
        c.fail(key(selp, "polygon"),
               fmt::format("expected at least 3 [x, y] points, found {}", sel.polygon.size()));
        break;
      }
      for (std::size_t k = 0; k < sel.polygon.size(); ++k)
        if (!c.vec(idx(key(selp, "polygon"), k), sel.polygon[k], limits::kPixel, "[x, y]"))
          break;
      break;
    case SelectionKind::ScreenCircle:
      c.vec(key(selp, "center"), sel.pixel_center, limits::kPixel, "[x, y]");
      c.real(key(selp, "radius"), sel.radius, limits::kPixelRadius);
      break;
    case SelectionKind::UvRect: {
      const bool a = c.vec(key(selp, "uv_min"), sel.uv_min, limits::kUv, "[u, v]");
      const bool b = c.vec(key(selp, "uv_max"), sel.uv_max, limits::kUv, "[u, v]");
      if (a && b && (!(sel.uv_min.x < sel.uv_max.x) || !(sel.uv_min.y < sel.uv_max.y)))
        c.fail(key(selp, "uv_max"),
               fmt::format("expected uv_max > uv_min on both axes, found uv_min [{}, {}] and "
                           "uv_max [{}, {}]; swap the values that are the wrong way round",
                           sel.uv_min.x, sel.uv_min.y, sel.uv_max.x, sel.uv_max.y));
      break;
    }
    case SelectionKind::UvCircle:
      c.vec(key(selp, "uv_center"), sel.uv_center, limits::kUv, "[u, v]");
      c.real(key(selp, "uv_radius"), sel.uv_radius, limits::kUvRadius);
      break;
    default: break;
  }
  if (uv && sel.test == SelectionTest::Any)
    c.fail(key(selp, "test"), fmt::format("a \"{}\" selection tests each strand's root on the "
                                          "scalp only; remove \"test\" or set it to \"root\"",
                                          to_string(sel.kind)));
}

// Every kind of selection, for styling steps and ties.
void check_any_selection(Checker& c, const std::string& selp, const Selection& sel) {
  if (sel.kind == SelectionKind::Box) c.box(selp, sel.min, sel.max, false);
  if (sel.kind == SelectionKind::Sphere) c.sphere(selp, sel.center, sel.radius);
  check_selection(c, selp, sel);
  if (sel.kind == SelectionKind::Strands) {
    if (sel.strands.empty())
      c.fail(key(selp, "strands"), "expected at least one strand index, found an empty list; "
                                   "use \"kind\": \"all\" to select every strand");
    for (std::size_t k = 0; k < sel.strands.size(); ++k)
      if (sel.strands[k] < 0)
        c.fail(idx(key(selp, "strands"), k),
               fmt::format("expected a strand index >= 0, found {}", sel.strands[k]));
  }
}

void check_styling(Checker& c, const Document& d) {
  for (std::size_t i = 0; i < d.styling.size(); ++i) {
    const StylingStep& s = d.styling[i];
    const std::string sp = idx("styling", i);
    const bool name_ok = !s.tool.empty() && std::all_of(s.tool.begin(), s.tool.end(), [](char ch) {
      return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    });
    if (!name_ok)
      c.fail(key(sp, "tool"), fmt::format("expected a tool name of lower-case letters, digits, "
                                          "'_' or '-', e.g. \"cut\", found \"{}\"", s.tool));
    c.params(key(sp, "params"), s.params);
    check_any_selection(c, key(sp, "selection"), s.selection);
  }
}

void check_ties(Checker& c, const Document& d) {
  for (std::size_t i = 0; i < d.ties.size(); ++i) {
    const Tie& t = d.ties[i];
    const std::string tp = idx("ties", i);
    c.vec(key(tp, "center"), t.center, limits::kWorld, "[x, y, z]");
    if (c.vec(key(tp, "normal"), t.normal, limits::kWorld, "[x, y, z]") &&
        !(t.normal.x * t.normal.x + t.normal.y * t.normal.y + t.normal.z * t.normal.z > 1e-12))
      c.fail(key(tp, "normal"), "expected the direction the hair passes through the tie, found a "
                                "zero vector; e.g. [0, -0.5, -1] for a ponytail at the back");
    c.real(key(tp, "radius"), t.radius, limits::kTieRadius);
    check_any_selection(c, key(tp, "region"), t.region);
  }
}

}  // namespace

std::vector<Problem> validate_all(const Document& doc) {
  Checker c;
  check_head(c, doc.head);
  check_views(c, doc);
  check_surfaces(c, doc);
  check_templates(c, doc);
  check_volume(c, doc.volume);
  check_parameters(c, doc.parameters);
  check_styling(c, doc);
  check_ties(c, doc);
  return std::move(c.out);
}

Status validate(const Document& doc) {
  std::vector<Problem> problems = validate_all(doc);
  if (problems.empty()) return {};
  return bad_input(problems.front().text());
}

std::vector<Problem> check_files(const Document& doc) {
  namespace fs = std::filesystem;
  std::vector<Problem> out;
  const std::string base =
      doc.base_dir.empty() ? fs::current_path().string() : fs::absolute(doc.base_dir).string();
  auto check = [&](const std::string& path, const std::string& file, std::string_view what) {
    if (file.empty()) return;
    const fs::path resolved = fs::absolute(resolve_path(doc, file)).lexically_normal();
    std::error_code ec;
    const auto st = fs::status(resolved, ec);
    std::string message;
    if (!fs::exists(st))
      message = fmt::format("{} not found: {} (relative paths start at the project file's "
                            "folder {}; move the file there or correct the path)",
                            what, resolved.string(), base);
    else if (!fs::is_regular_file(st))
      message = fmt::format("{} is not a regular file: {}", what, resolved.string());
    else
      return;
    out.push_back({Severity::Error, ErrorKind::NotFound, path, std::move(message)});
  };
  if (doc.head.kind == HeadKind::Mesh) check("head.mesh", doc.head.mesh, "head mesh");
  for (std::size_t i = 0; i < doc.views.size(); ++i)
    check(idx("views", i) + ".photo", doc.views[i].photo, "photo");
  check("parameters.growth.length_map", doc.parameters.growth.length_map, "length map");
  check("parameters.growth.density_map", doc.parameters.growth.density_map, "density map");
  return out;
}

}  // namespace coif::project
