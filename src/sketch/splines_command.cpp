#include "coif/sketch/splines_command.h"

#include <algorithm>
#include <charconv>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/imaging/image.h"
#include "coif/project/project_io.h"

namespace coif::sketch {

Result<std::size_t> find_view(const project::Document& doc, std::string_view name) {
  std::size_t index = 0;
  const auto [ptr, ec] = std::from_chars(name.data(), name.data() + name.size(), index);
  const bool numeric = ec == std::errc() && ptr == name.data() + name.size();
  std::string list;
  for (std::size_t i = 0; i < doc.views.size(); ++i)
    list += fmt::format("{}{} ({})", i ? ", " : "", i, project::to_string(doc.views[i].side));
  if (numeric) {
    if (index < doc.views.size()) return index;
  } else {
    project::ViewSide side;
    if (project::parse_enum(name, side))
      for (std::size_t i = 0; i < doc.views.size(); ++i)
        if (doc.views[i].side == side) return i;
  }
  return bad_input(fmt::format("--view {}: no such view; the project's views are: {}", name,
                               list.empty() ? "none" : list));
}

Result<SplinesSummary> run_splines_command(const SplinesCommandArgs& args, Progress& progress) {
  auto doc = project::load_project(args.project);
  if (!doc) return doc.error();
  auto vi = find_view(*doc, args.view);
  if (!vi) return vi.error();
  // Check the destination before the slow work.
  const auto parent = std::filesystem::absolute(args.out).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec))
    return not_found(fmt::format("--out {}: the folder {} does not exist", args.out.string(),
                                 parent.string()));
  auto photo = load_view_photo(*doc, *vi);
  if (!photo) return photo.error();
  auto head = load_project_head(*doc);
  if (!head) return head.error();
  if (progress.cancelled()) return cancelled();
  imaging::OrientationField field;
  {
    auto f = imaging::compute_photo_orientation_field(*photo,
                                                      orientation_params(doc->parameters.imaging));
    if (!f) return f.error().prepend(fmt::format("views[{}]", *vi));
    field = std::move(*f);
  }
  auto vs = build_view_sketch(*doc, *vi, *head, &field, args.sketch);
  if (!vs) return vs.error();
  auto img = draw_sketch_overlay(*photo, field, *vs, args.overlay);
  if (!img) return img.error();
  COIF_TRY(imaging::write_image(*img, args.out));
  SplinesSummary s;
  s.view = *vi;
  s.strokes = vs->strokes.size();
  for (const auto& st : vs->strokes)
    for (std::size_t i = 0; i < st.photo.control.size(); ++i)
      s.max_snap_px = std::max(s.max_snap_px, glm::length(st.photo.control[i] - st.photo.drawn[i]));
  return s;
}

}  // namespace coif::sketch
