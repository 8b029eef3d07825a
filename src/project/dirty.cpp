#include "coif/project/dirty.h"

#include <type_traits>

#include "coif/project/param_schema.h"

namespace coif::project {

std::string_view to_string(Stage s) {
  switch (s) {
    case Stage::Imaging: return "imaging";
    case Stage::Sketch: return "sketch";
    case Stage::Surfaces: return "surfaces";
    case Stage::Volume: return "volume";
    case Stage::Field: return "field";
    case Stage::Growth: return "growth";
    case Stage::Styling: return "styling";
    case Stage::Render: return "render";
  }
  return "?";
}

std::optional<Stage> first_dirty_stage(const Command& command) {
  return std::visit([](const auto& c) -> std::optional<Stage> {
    using T = std::decay_t<decltype(c)>;
    // A new, removed or replaced photo needs its orientation field (re)computed.
    if constexpr (std::is_same_v<T, AddView> || std::is_same_v<T, RemoveView> ||
                  std::is_same_v<T, SetViewPhoto>) {
      return Stage::Imaging;
    // The 2D fields live in photo pixels, so a new side or alignment only moves the lifted
    // splines; the head is what strokes are lifted onto.
    } else if constexpr (std::is_same_v<T, SetViewSide> || std::is_same_v<T, SetAlignment> ||
                         std::is_same_v<T, AddStroke> || std::is_same_v<T, RemoveStroke> ||
                         std::is_same_v<T, SetStrokePoints> || std::is_same_v<T, SetStrokeKind> ||
                         std::is_same_v<T, SetStrokeSnap> || std::is_same_v<T, SetPointDepth> ||
                         std::is_same_v<T, SetHead>) {
      return Stage::Sketch;
    } else if constexpr (std::is_same_v<T, AddSurface> || std::is_same_v<T, RemoveSurface> ||
                         std::is_same_v<T, SetSurface> || std::is_same_v<T, AddTemplate> ||
                         std::is_same_v<T, SetTemplateTransform> ||
                         std::is_same_v<T, SetTemplateParams> ||
                         std::is_same_v<T, RemoveTemplate>) {
      return Stage::Surfaces;
    } else if constexpr (std::is_same_v<T, AddStrokes>) {
      return Stage::Sketch;
    } else if constexpr (std::is_same_v<T, SetViewPhotoWeight>) {
      return Stage::Field;  // it weights the photo's targets in the solve, nothing before it
    } else if constexpr (std::is_same_v<T, SetVolumeSettings> || std::is_same_v<T, AddVolumeEdit>) {
      return Stage::Volume;
    } else if constexpr (std::is_same_v<T, SetViewMask> || std::is_same_v<T, SetHull>) {
      // The masks (cached per photo, pipeline/photo_masks.h) carve the volume and are the hull
      // that strokes off the head are lifted onto (sketch/lift.h), so they re-lift the sketch;
      // they never change the orientation fields.
      return Stage::Sketch;
    } else if constexpr (std::is_same_v<T, SetParameters>) {
      return std::visit([](const auto& p) -> Stage {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, ImagingParams>) return Stage::Imaging;
        else if constexpr (std::is_same_v<P, FieldParams>) return Stage::Field;
        else if constexpr (std::is_same_v<P, GrowthParams>) return Stage::Growth;
        else return Stage::Render;
      }, c.params);
    } else if constexpr (std::is_same_v<T, SetParameter>) {
      const ParamRef r = find_document_param(c.path);
      return r.group ? r.group->stage : Stage::Imaging;  // unknown paths are refused anyway
    } else if constexpr (std::is_same_v<T, SetTies>) {
      return Stage::Volume;  // the ring holds the field inside it, and growth routes through it
    } else if constexpr (std::is_same_v<T, SetSeeds>) {
      return Stage::Growth;  // follicle sampling is the first random step
    } else if constexpr (std::is_same_v<T, AddStylingStep> || std::is_same_v<T, RemoveStylingStep> ||
                         std::is_same_v<T, SetStylingStep> || std::is_same_v<T, MoveStylingStep>) {
      return Stage::Styling;
    } else {
      static_assert(std::is_same_v<T, SetName>, "every command needs a stage");
      return std::nullopt;  // the name shows in the title bar only
    }
  }, command);
}

StageMask dirty_stages(const Command& command) {
  const std::optional<Stage> first = first_dirty_stage(command);
  return first ? from_stage(*first) : 0;
}

}  // namespace coif::project
