#pragma once
// The head model as the volume stage's BodyQuery (volume.h): inside -> inside, closest ->
// closest point, normal and part. Borrows the model, which must outlive it.
#include "coif/head/head_model.h"
#include "coif/volume/volume.h"

namespace coif::volume {

class HeadBody final : public BodyQuery {
 public:
  explicit HeadBody(const head::HeadModel& head) : head_(head) {}
  bool inside(const glm::dvec3& p) const override { return head_.inside(p); }
  BodyPoint closest(const glm::dvec3& p) const override {
    const head::SurfacePoint s = head_.closest(p);
    // volume::BodyPart mirrors head::BodyPart member for member (volume.h).
    return {s.point, s.normal, static_cast<BodyPart>(s.part)};
  }

 private:
  const head::HeadModel& head_;
};

}  // namespace coif::volume
