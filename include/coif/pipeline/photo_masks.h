#pragma once
// The photos' hair masks as the volume stage uses them for the visual hull
// (volume/photo_hull.h), cached per view across pipeline updates.
//
// Per view, in order:
//   1. the mask as computed from the photo (imaging/hair_mask.h): the alpha matte ("alpha", or
//      "auto" when the photo has a non-trivial alpha channel), else grabCut ("segment", or
//      "auto" otherwise) seeded by the view's strokes, its orientation texture and the head
//      projected through the view's aligned camera. Cached under a key of everything it reads:
//      the photo file (path, size, modification time), the mask source, the strokes, the
//      resolved alignment, the side and the head; a growth, field or styling edit, or a mask
//      brush stroke, does not recompute it;
//   2. the view's brush edits replayed over it (cheap; cached under the edit list);
//   3. its distance map at <= 512 px and the world -> map projection, for the carve.
// A view takes part only when it is aligned (landmarks, or an alignment other than the default
// identity) and its mask is usable: a mask that is empty, covers nearly the whole photo, or
// could not be made (no alpha, grabCut failed, the photo does not load) gives a warning naming
// the view, "views[1] (left.png): ...", and that view carves nothing; the build goes on.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "coif/head/head_model.h"
#include "coif/imaging/hair_mask.h"
#include "coif/project/document.h"
#include "coif/volume/photo_hull.h"

namespace coif::pipeline {

struct ViewMaskState {
  bool used = false;     ///< the view carves the volume
  std::string method;    ///< "alpha", "segment", or "" when no mask was made
  std::string skipped;   ///< why the view carves nothing ("" when used)
  double coverage = 0;   ///< fraction of the photo that is hair after the edits
};

class PhotoMasks {
 public:
  PhotoMasks();
  ~PhotoMasks();
  PhotoMasks(PhotoMasks&&) noexcept;
  PhotoMasks& operator=(PhotoMasks&&) noexcept;

  /// Brings every view's mask up to date with `doc`, computing only the masks whose key
  /// changed (views in parallel). `head_generation` changes whenever the head is reloaded.
  /// Logs a warning for each unusable view whose reason is new since the last update (so a
  /// project warns once, not after every edit); never fails.
  void update(const project::Document& doc, const head::HeadModel& head, int head_generation);

  /// The usable views, ready for volume::carve_photo_hull.
  std::vector<volume::HullView> hull_views() const;
  /// One per document view, after the last update().
  const std::vector<ViewMaskState>& states() const;
  /// View `view`'s mask after its edits, at the photo's size; nullptr when it has none.
  const imaging::HairMask* mask(std::size_t view) const;
  /// The world box of the hair the usable views show (their masks' bounding boxes through
  /// their cameras): per axis, NaN where no view measures it (y from every view, x from front
  /// and back, z from left and right).
  void hair_extent(glm::dvec3& lo, glm::dvec3& hi) const;
  /// Masks computed from photos since this object was made (cache misses): the pipeline's
  /// caching test counts them.
  int computed() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// True when the view's photo is placed on the head: it has landmarks, or its scale, rotation
/// or translation differ from the default identity (a photo never aligned says nothing about
/// where the hair is in 3D).
bool view_is_aligned(const project::View& view);

}  // namespace coif::pipeline
