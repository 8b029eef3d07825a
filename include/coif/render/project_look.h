#pragma once
// The project's look (parameters.render: key and fill light, hair colour) in the renderer's
// terms, for every place that renders a project: `coif render`, the app's 3D view and its hair
// over the photos.
#include "coif/project/document.h"
#include "coif/render/hair_renderer.h"

namespace coif::render {

inline Light to_light(const project::Light& l) {
  return Light{glm::vec3(l.position), glm::vec3(l.color), static_cast<float>(l.intensity)};
}

/// Sets the lights and the hair's base colour from `params`; everything else is kept.
inline void apply_project_look(const project::RenderParams& params, RenderSettings& settings) {
  settings.key = to_light(params.key_light);
  settings.fill = to_light(params.fill_light);
  settings.hair.base_color = glm::vec3(params.hair_color);
}

}  // namespace coif::render
