#include "coif/styling/selection.h"

#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/parallel.h"
#include "coif/head/head_model.h"

namespace coif::styling {

SelectionSpec from_project(const project::Selection& sel) {
  SelectionSpec s;
  s.invert = sel.invert;
  // The project's default "test" per kind lives in one place (project::effective_test).
  s.test = project::effective_test(sel) == project::SelectionTest::Any ? PointTest::AnyPoint
                                                                      : PointTest::Root;
  auto screen = [&](SelectKind k) {
    s.kind = k;
    // Column-major storage, as glm keeps it: element 4 * column + row.
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) s.view_projection[c][r] = sel.view_projection[4 * c + r];
    s.viewport = sel.viewport;
  };
  switch (sel.kind) {
    case project::SelectionKind::All: s.kind = SelectKind::All; break;
    case project::SelectionKind::None: s.kind = SelectKind::None; break;
    case project::SelectionKind::Box:
      s.kind = SelectKind::Box;
      s.box_min = sel.min;
      s.box_max = sel.max;
      break;
    case project::SelectionKind::Sphere:
      s.kind = SelectKind::Sphere;
      s.center = sel.center;
      s.radius = sel.radius;
      break;
    case project::SelectionKind::Strands:
      s.kind = SelectKind::Strands;
      s.strands = sel.strands;
      break;
    case project::SelectionKind::ScreenRect:
      screen(SelectKind::ScreenRect);
      s.rect_min = {sel.rect.x, sel.rect.y};
      s.rect_max = {sel.rect.z, sel.rect.w};
      break;
    case project::SelectionKind::ScreenLasso:
      screen(SelectKind::ScreenLasso);
      s.polygon = sel.polygon;
      break;
    case project::SelectionKind::ScreenCircle:
      screen(SelectKind::ScreenCircle);
      s.circle_center = sel.pixel_center;
      s.circle_radius = sel.radius;
      break;
    case project::SelectionKind::UvRect:
      s.kind = SelectKind::UvRect;
      s.rect_min = sel.uv_min;
      s.rect_max = sel.uv_max;
      break;
    case project::SelectionKind::UvCircle:
      s.kind = SelectKind::UvCircle;
      s.circle_center = sel.uv_center;
      s.circle_radius = sel.uv_radius;
      break;
  }
  return s;
}

bool project_to_pixels(const glm::dmat4& vp, const glm::dvec2& viewport, const glm::dvec3& p,
                       glm::dvec2& r_px) {
  const glm::dvec4 c = vp * glm::dvec4(p, 1.0);
  if (!(c.w > 0.0)) return false;
  r_px = {(c.x / c.w * 0.5 + 0.5) * viewport.x, (0.5 - c.y / c.w * 0.5) * viewport.y};
  return true;
}

bool inside_polygon(const std::vector<glm::dvec2>& poly, const glm::dvec2& q) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const glm::dvec2& a = poly[i];
    const glm::dvec2& b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x)
      in = !in;
  }
  return in;
}

Mask select_all(const Strands& strands) { return Mask(strands.strand_count(), 1); }
Mask select_none(const Strands& strands) { return Mask(strands.strand_count(), 0); }
void invert(Mask& mask) {
  for (auto& m : mask) m = m ? 0 : 1;
}
std::size_t count_selected(const Mask& mask) {
  std::size_t n = 0;
  for (auto m : mask) n += m ? 1 : 0;
  return n;
}

Status check_mask(const Strands& strands, const Mask& mask, const std::string& tool) {
  if (mask.size() != strands.strand_count())
    return bad_input(fmt::format("{}: the selection has {} flags for {} strands; evaluate the "
                                 "selection on these strands (styling::select)",
                                 tool, mask.size(), strands.strand_count()));
  return {};
}

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Status check_spec(const Strands& strands, const SelectionSpec& s, const head::HeadModel* head,
                  const std::string& path) {
  auto fail = [&](const std::string& field, const std::string& msg) -> Status {
    return bad_input(fmt::format("{}.{}: {}", path, field, msg));
  };
  const bool screen = s.kind == SelectKind::ScreenRect || s.kind == SelectKind::ScreenLasso ||
                      s.kind == SelectKind::ScreenCircle;
  if (screen) {
    if (!(s.viewport.x > 0.0 && s.viewport.y > 0.0))
      return fail("viewport", fmt::format("expected a positive size in pixels, found {} x {}",
                                          s.viewport.x, s.viewport.y));
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(s.view_projection[c][r]))
          return fail("view_projection", "expected finite numbers");
  }
  switch (s.kind) {
    case SelectKind::All:
    case SelectKind::None: break;
    case SelectKind::Strands:
      for (std::size_t k = 0; k < s.strands.size(); ++k)
        if (s.strands[k] < 0 || std::size_t(s.strands[k]) >= strands.strand_count())
          return fail(fmt::format("strands[{}]", k),
                      fmt::format("strand {} does not exist (there are {} strands)", s.strands[k],
                                  strands.strand_count()));
      break;
    case SelectKind::Box:
      if (!finite(s.box_min) || !finite(s.box_max) || s.box_min.x > s.box_max.x ||
          s.box_min.y > s.box_max.y || s.box_min.z > s.box_max.z)
        return fail("max", "expected finite corners with min <= max on every axis");
      break;
    case SelectKind::Sphere:
      if (!finite(s.center) || !(s.radius > 0.0) || !std::isfinite(s.radius))
        return fail("radius", fmt::format("expected a finite radius > 0 cm, found {}", s.radius));
      break;
    case SelectKind::ScreenRect:
    case SelectKind::UvRect:
      if (!(s.rect_min.x <= s.rect_max.x && s.rect_min.y <= s.rect_max.y))
        return fail("rect_max", "expected rect_min <= rect_max on both axes");
      break;
    case SelectKind::ScreenLasso:
      if (s.polygon.size() < 3)
        return fail("polygon", fmt::format("expected at least 3 vertices, found {}",
                                           s.polygon.size()));
      break;
    case SelectKind::ScreenCircle:
    case SelectKind::UvCircle:
      if (!(s.circle_radius > 0.0))
        return fail("circle_radius", fmt::format("expected a radius > 0, found {}", s.circle_radius));
      break;
  }
  if ((s.kind == SelectKind::UvRect || s.kind == SelectKind::UvCircle) && head == nullptr)
    return fail("kind", "a scalp-uv selection needs the head model; none was given");
  return {};
}

}  // namespace

Result<Mask> select(const Strands& strands, const SelectionSpec& s, const head::HeadModel* head,
                    const std::string& path) {
  COIF_TRY(check_spec(strands, s, head, path));
  const std::size_t n = strands.strand_count();
  Mask mask(n, 0);
  auto point_hit = [&](const glm::dvec3& p) -> bool {
    switch (s.kind) {
      case SelectKind::Box:
        return p.x >= s.box_min.x && p.y >= s.box_min.y && p.z >= s.box_min.z &&
               p.x <= s.box_max.x && p.y <= s.box_max.y && p.z <= s.box_max.z;
      case SelectKind::Sphere: {
        const glm::dvec3 d = p - s.center;
        return glm::dot(d, d) <= s.radius * s.radius;
      }
      case SelectKind::ScreenRect:
      case SelectKind::ScreenLasso:
      case SelectKind::ScreenCircle: {
        glm::dvec2 q;
        if (!project_to_pixels(s.view_projection, s.viewport, p, q)) return false;
        if (s.kind == SelectKind::ScreenRect)
          return q.x >= s.rect_min.x && q.y >= s.rect_min.y && q.x <= s.rect_max.x &&
                 q.y <= s.rect_max.y;
        if (s.kind == SelectKind::ScreenCircle) {
          const glm::dvec2 d = q - s.circle_center;
          return glm::dot(d, d) <= s.circle_radius * s.circle_radius;
        }
        return inside_polygon(s.polygon, q);
      }
      default: return false;
    }
  };
  switch (s.kind) {
    case SelectKind::All: mask.assign(n, 1); break;
    case SelectKind::None: break;
    case SelectKind::Strands:
      for (int i : s.strands) mask[std::size_t(i)] = 1;
      break;
    case SelectKind::UvRect:
    case SelectKind::UvCircle:
      parallel_for(0, std::int64_t(n), [&](std::int64_t i) {
        const auto uv = head->scalp_to_uv(glm::dvec3(strands.positions[strands.offsets[i]]));
        if (!uv) return;
        bool hit;
        if (s.kind == SelectKind::UvRect) {
          hit = uv->x >= s.rect_min.x && uv->y >= s.rect_min.y && uv->x <= s.rect_max.x &&
                uv->y <= s.rect_max.y;
        } else {
          const glm::dvec2 d = *uv - s.circle_center;
          hit = glm::dot(d, d) <= s.circle_radius * s.circle_radius;
        }
        mask[std::size_t(i)] = hit ? 1 : 0;
      });
      break;
    default:
      parallel_for(0, std::int64_t(n), [&](std::int64_t i) {
        const auto pts = strands.strand_positions(std::size_t(i));
        const std::size_t last = s.test == PointTest::Root ? 1 : pts.size();
        for (std::size_t k = 0; k < last; ++k)
          if (point_hit(glm::dvec3(pts[k]))) {
            mask[std::size_t(i)] = 1;
            break;
          }
      });
  }
  if (s.invert) invert(mask);
  return mask;
}

}  // namespace coif::styling
