#include "coif/pipeline/project_volume.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "coif/head/mesh_arrays.h"

namespace coif::pipeline {

Result<volume::VolumeSpec> volume_spec(const project::Volume& v, const head::HeadModel& head,
                                       std::span<const volume::SurfaceView> surfaces,
                                       const AutoBoxHints& hints) {
  if (v.bounds.mode == project::BoundsMode::Explicit) {
    volume::VolumeSpec spec;
    spec.box_min = v.bounds.min;
    spec.box_max = v.bounds.max;
    spec.cell_size = v.cell_size;
    return spec;
  }
  const glm::dvec3 head_lo = head.bounds_min(), head_hi = head.bounds_max();
  std::vector<glm::dvec3> points = {head_lo, head_hi};
  // The scalp's reach: hair stands off the crown and sides and falls behind and below it.
  const head::MeshArrays m = head::mesh_arrays(head.mesh());
  glm::dvec3 scalp_lo(INFINITY), scalp_hi(-INFINITY);
  for (std::size_t t = 0; 3 * t + 2 < m.indices.size(); ++t) {
    if (!head.is_scalp_face(int(t))) continue;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 p(m.positions[m.indices[3 * t + k]]);
      scalp_lo = glm::min(scalp_lo, p);
      scalp_hi = glm::max(scalp_hi, p);
    }
  }
  if (scalp_lo.x <= scalp_hi.x) {
    const double fall = hints.hair_length > 0 ? hints.hair_length : 0.0;
    points.push_back({scalp_lo.x - kAutoBoxSides, std::max(head_lo.y, scalp_lo.y - fall),
                      scalp_lo.z - kAutoBoxBehind});
    points.push_back({scalp_hi.x + kAutoBoxSides, scalp_hi.y + kAutoBoxAbove, scalp_hi.z});
  }
  for (const auto& s : surfaces) points.insert(points.end(), s.vertices.begin(), s.vertices.end());
  // The photos' hair, where they measure it; a wild mask cannot blow the box up.
  glm::dvec3 lo = head_lo, hi = head_hi;
  for (int a = 0; a < 3; ++a) {
    if (std::isfinite(hints.hair_min[a])) lo[a] = std::max(hints.hair_min[a], head_lo[a] - 30.0);
    if (std::isfinite(hints.hair_max[a])) hi[a] = std::min(hints.hair_max[a], head_hi[a] + 30.0);
  }
  points.push_back(lo);
  points.push_back(hi);
  auto spec = volume::auto_box(points, v.bounds.margin, v.cell_size);
  if (!spec) spec.error().prepend("volume.bounds");
  return spec;
}

std::vector<volume::VolumeEdit> volume_edits(std::span<const project::VolumeEdit> edits) {
  using project::VolumeOp;
  std::vector<volume::VolumeEdit> out;
  out.reserve(edits.size());
  auto mode = [](project::SelectMode m) {
    return m == project::SelectMode::Add ? volume::SelectMode::Add : volume::SelectMode::Remove;
  };
  for (const project::VolumeEdit& e : edits) {
    switch (e.op) {
      case VolumeOp::SelectBox: out.push_back(volume::SelectBox{e.min, e.max, mode(e.mode)}); break;
      case VolumeOp::SelectSphere:
        out.push_back(volume::SelectSphere{e.center, e.radius, mode(e.mode)});
        break;
      case VolumeOp::Unselect:
        if (e.shape == project::RegionShape::Box)
          out.push_back(volume::SelectBox{e.min, e.max, volume::SelectMode::Remove});
        else if (e.shape == project::RegionShape::Sphere)
          out.push_back(volume::SelectSphere{e.center, e.radius, volume::SelectMode::Remove});
        else
          out.push_back(volume::ClearSelection{});
        break;
      case VolumeOp::Hide: out.push_back(volume::Hide{volume::Target::Selected}); break;
      case VolumeOp::UnhideAll: out.push_back(volume::UnhideAll{}); break;
      case VolumeOp::DeleteSelected: out.push_back(volume::DeleteCells{volume::Target::Selected}); break;
      case VolumeOp::DeleteUnselected:
        out.push_back(volume::DeleteCells{volume::Target::Unselected});
        break;
      case VolumeOp::Undo: out.push_back(volume::Undo{}); break;
      case VolumeOp::Reset: out.push_back(volume::Reset{}); break;
    }
  }
  return out;
}

}  // namespace coif::pipeline
