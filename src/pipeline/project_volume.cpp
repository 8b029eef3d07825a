#include "coif/pipeline/project_volume.h"

#include <fmt/format.h>

namespace coif::pipeline {

Result<volume::VolumeSpec> volume_spec(const project::Volume& v, const head::HeadModel& head,
                                       std::span<const volume::SurfaceView> surfaces) {
  if (v.bounds.mode == project::BoundsMode::Explicit) {
    volume::VolumeSpec spec;
    spec.box_min = v.bounds.min;
    spec.box_max = v.bounds.max;
    spec.cell_size = v.cell_size;
    return spec;
  }
  std::vector<glm::dvec3> points = {head.bounds_min(), head.bounds_max()};
  for (const auto& s : surfaces) points.insert(points.end(), s.vertices.begin(), s.vertices.end());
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
