#include "coif/volume/volume_edit.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "coif/core/parallel.h"

namespace coif::volume {
namespace {

template <class... Ts>
struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

bool finite(const glm::dvec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

const char* target_name(Target t) { return t == Target::Selected ? "selected" : "unselected"; }

Status validate(const VolumeEdit& edit, size_t position) {
  auto fail = [&](const std::string& what) -> Status {
    return bad_input(fmt::format("volume edit {} ({}): {}", position, describe(edit), what));
  };
  if (const auto* box = std::get_if<SelectBox>(&edit)) {
    if (!finite(box->min) || !finite(box->max))
      return fail("a box corner is not a finite number; give both corners in cm");
    if (box->min.x > box->max.x || box->min.y > box->max.y || box->min.z > box->max.z)
      return fail("the box's min corner exceeds its max corner; swap them");
  } else if (const auto* s = std::get_if<SelectSphere>(&edit)) {
    if (!finite(s->center)) return fail("the centre is not a finite number; give it in cm");
    if (!std::isfinite(s->radius) || s->radius < 0)
      return fail(fmt::format("radius {} is not a non-negative number; use a radius in cm",
                              s->radius));
  }
  return {};
}

// Applies `select(centre)` to every selectable cell (not hidden, deleted or body) of the index
// box [lo, hi] (clamped to the grid).
template <class Inside>
void select_region(Volume& v, glm::dvec3 lo, glm::dvec3 hi, SelectMode mode, Inside&& inside) {
  const Grid& g = v.grid;
  const glm::dvec3 a = glm::floor((lo - g.origin) / g.cell - 0.5);
  const glm::dvec3 b = glm::ceil((hi - g.origin) / g.cell - 0.5);
  const glm::ivec3 c0 = glm::ivec3(glm::clamp(a, glm::dvec3(0), glm::dvec3(g.dims - 1)));
  const glm::ivec3 c1 = glm::ivec3(glm::clamp(b, glm::dvec3(-1), glm::dvec3(g.dims - 1)));
  parallel_for(c0.z, c1.z + 1, [&](std::int64_t k) {
    for (int j = c0.y; j <= c1.y; ++j)
      for (int i = c0.x; i <= c1.x; ++i) {
        const std::int64_t idx = g.index(i, j, int(k));
        std::uint8_t& m = v.marks[idx];
        if ((m & (kHidden | kDeleted)) || v.kind[idx] == CellKind::Body) continue;
        if (!inside(g.center({i, j, int(k)}))) continue;
        if (mode == SelectMode::Add) m |= kSelected;
        else m &= std::uint8_t(~kSelected);
      }
  });
}

template <class Body>
void for_all(Volume& v, Body&& body) {
  const std::int64_t n = v.grid.count();
  parallel_for(0, n, [&](std::int64_t i) { body(i, v.marks[i]); });
}

void apply_one(Volume& v, const VolumeEdit& edit) {
  std::visit(
      Overloaded{
          [&](const SelectBox& e) {
            select_region(v, e.min, e.max, e.mode, [&](const glm::dvec3& c) {
              return c.x >= e.min.x && c.y >= e.min.y && c.z >= e.min.z && c.x <= e.max.x &&
                     c.y <= e.max.y && c.z <= e.max.z;
            });
          },
          [&](const SelectSphere& e) {
            const double r2 = e.radius * e.radius;
            select_region(v, e.center - e.radius, e.center + e.radius, e.mode,
                          [&](const glm::dvec3& c) {
                            const glm::dvec3 d = c - e.center;
                            return d.x * d.x + d.y * d.y + d.z * d.z <= r2;
                          });
          },
          [&](const ClearSelection&) {
            for_all(v, [](std::int64_t, std::uint8_t& m) { m &= std::uint8_t(~kSelected); });
          },
          [&](const Hide& e) {
            const bool want = e.target == Target::Selected;
            for_all(v, [&](std::int64_t, std::uint8_t& m) {
              if (m & (kHidden | kDeleted)) return;
              if (((m & kSelected) != 0) == want) m = std::uint8_t((m | kHidden) & ~kSelected);
            });
          },
          [&](const UnhideAll&) {
            for_all(v, [](std::int64_t, std::uint8_t& m) { m &= std::uint8_t(~kHidden); });
          },
          [&](const DeleteCells& e) {
            const bool want = e.target == Target::Selected;
            for_all(v, [&](std::int64_t i, std::uint8_t& m) {
              if (m & (kHidden | kDeleted)) return;
              if (v.kind[i] == CellKind::Body) return;  // already removed; never "un-body" it
              if (((m & kSelected) != 0) == want) m = std::uint8_t((m | kDeleted) & ~kSelected);
            });
          },
          [&](const Undo&) {},   // resolved by effective_edits
          [&](const Reset&) {
            // The hull's carve is not a pruning edit: Reset brings back what the artist
            // deleted, never what the photos carved.
            for_all(v, [](std::int64_t, std::uint8_t& m) { m = std::uint8_t(m & kCarved); });
          },
      },
      edit);
}

}  // namespace

std::string describe(const VolumeEdit& edit) {
  return std::visit(
      Overloaded{
          [](const SelectBox& e) {
            return std::string(e.mode == SelectMode::Add ? "select box" : "unselect box");
          },
          [](const SelectSphere& e) {
            return std::string(e.mode == SelectMode::Add ? "select sphere" : "unselect sphere");
          },
          [](const ClearSelection&) { return std::string("clear selection"); },
          [](const Hide& e) { return fmt::format("hide {}", target_name(e.target)); },
          [](const UnhideAll&) { return std::string("unhide all"); },
          [](const DeleteCells& e) { return fmt::format("delete {}", target_name(e.target)); },
          [](const Undo&) { return std::string("undo"); },
          [](const Reset&) { return std::string("reset"); },
      },
      edit);
}

std::vector<VolumeEdit> effective_edits(std::span<const VolumeEdit> edits) {
  std::vector<VolumeEdit> stack;
  for (const VolumeEdit& e : edits) {
    if (std::holds_alternative<Undo>(e)) {
      if (!stack.empty()) stack.pop_back();
    } else {
      stack.push_back(e);
    }
  }
  // A Reset clears every mark, so nothing before the last one matters (but it stays in the
  // stack above until then, so that an Undo can bring the earlier edits back).
  auto last_reset = std::find_if(stack.rbegin(), stack.rend(), [](const VolumeEdit& e) {
    return std::holds_alternative<Reset>(e);
  });
  if (last_reset != stack.rend()) stack.erase(stack.begin(), last_reset.base());
  return stack;
}

Status apply_edits(Volume& volume, std::span<const VolumeEdit> edits) {
  for (size_t i = 0; i < edits.size(); ++i) COIF_TRY(validate(edits[i], i));
  // Replayed from no pruning marks; the hull's carve (kCarved) is kept whichever runs first.
  for (std::uint8_t& m : volume.marks) m = std::uint8_t(m & kCarved);
  for (const VolumeEdit& e : effective_edits(edits)) apply_one(volume, e);
  return {};
}

}  // namespace coif::volume
