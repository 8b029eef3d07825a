#include "hair_probe.h"

#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#if COIF_PIPELINE_HAS_SURFACES
#include "coif/sketch/view_frame.h"
#endif

namespace coif::pipeline {

std::vector<std::function<bool(const glm::dvec3&)>> hair_probes(const project::Document& doc,
                                                                const PhotoMasks& masks,
                                                                double margin_cm) {
  std::vector<std::function<bool(const glm::dvec3&)>> out(doc.views.size());
#if COIF_PIPELINE_HAS_SURFACES
  // hull_views() lists the usable views in document order.
  const auto all = std::make_shared<const std::vector<volume::HullView>>(masks.hull_views());
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < masks.states().size(); ++i)
    if (masks.states()[i].used) index.push_back(i);
  if (index.size() != all->size()) return out;
  for (std::size_t a = 0; a < doc.views.size(); ++a) {
    const glm::dvec3 toward = sketch::view_frame(doc.views[a]).toward;
    std::vector<std::size_t> judges;
    for (std::size_t k = 0; k < index.size(); ++k) {
      if (index[k] == a) continue;
      const glm::dvec3 tk = sketch::view_frame(doc.views[index[k]]).toward;
      if (std::abs(glm::dot(tk, toward)) < 0.9) judges.push_back(k);
    }
    if (judges.empty()) continue;
    out[a] = [all, judges, margin_cm](const glm::dvec3& p) {
      bool judged = false;
      for (std::size_t k : judges) {
        const volume::HullView& v = (*all)[k];
        const double x = glm::dot(v.to_x, p) + v.offset.x, y = glm::dot(v.to_y, p) + v.offset.y;
        if (!(x >= 0 && y >= 0 && x < v.width && y < v.height)) continue;  // outside the photo
        judged = true;
        const std::size_t i = std::size_t(int(y)) * std::size_t(v.width) + std::size_t(int(x));
        if (double(v.distance_px[i]) * v.cm_per_pixel > margin_cm) return false;
      }
      return judged;
    };
  }
#else
  (void)masks;
  (void)margin_cm;
#endif
  return out;
}

}  // namespace coif::pipeline
