#pragma once
// Strokes traced on the suite's photos as an artist would (issue #12 item 1): along strands that
// are really visible in each photo, a few control points each, neighbouring strokes grouped into
// guide surfaces (a project's strokes act only through surfaces), at most 20 strokes in all.
//
// Visibility per view: every strand point is projected into the view (head-view u, v and the
// depth d toward the camera, sketch/view_frame.h); a point is visible when it is within
// `depth_tolerance_cm` of the front-most hair point in its `cell_cm` cell and no part of the body
// lies between it and the camera (HeadModel::segment_hits), and, where it lies over the head, the
// head faces the camera there (min_facing). A candidate stroke is a strand's
// longest run of consecutive visible points at least `min_length_cm` long in the photo.
// Surfaces: anchors are chosen by farthest-point sampling of the runs' midpoints (longest run
// first), each paired with the longest run that starts 1-4 cm from it and runs within 35 degrees
// of it; the pair becomes one guide surface of two strokes. Deterministic (no randomness: the
// candidate order is the strand order).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "coif/core/result.h"
#include "coif/fidelity/groom.h"
#include "coif/fidelity/photos.h"
#include "coif/growth/strands.h"
#include "coif/head/head_model.h"
#include "coif/project/document.h"

namespace coif::fidelity {

struct TraceOptions {
  /// In the whole project, >= 2; its max_strokes / 2 surfaces (pairs of strokes) are shared out
  /// over the views in turn.
  int max_strokes = 20;
  int points_per_stroke = 6;    ///< control points, >= 2
  double min_length_cm = 6.0;   ///< shortest visible run traced, cm in the photo plane
  double cell_cm = 0.5;         ///< depth-buffer cell, cm
  double depth_tolerance_cm = 0.6;
  int candidate_stride = 4;     ///< every n-th strand is a candidate (speed), >= 1
  /// Over the head, a point is traced only where the head's normal under it faces the camera
  /// at least this much (cosine): strokes lifted onto skin seen edge-on get unreliable depths.
  double min_facing = 0.45;
};

/// One traced stroke: the photo pixels of its control points and the strand it follows.
struct TracedStroke {
  std::vector<glm::dvec2> pixels;
  std::size_t strand = 0;
  int first_point = 0, last_point = 0;  ///< the visible run, strand point indices
};

/// The strokes of one view, in surface order (strokes 2k and 2k+1 form surface k); empty when
/// the view shows no two neighbouring traceable strands. Strands listed in `exclude` are not
/// traced (ones an earlier attempt could not weave a surface through).
Result<std::vector<TracedStroke>> trace_view(const Strands& truth, const head::HeadModel& head,
                                             project::ViewSide side, const PhotoFraming& framing,
                                             int surfaces, const TraceOptions& options = {},
                                             std::span<const std::size_t> exclude = {});

/// What the project says besides its strokes.
struct ProjectSetup {
  std::string name;
  std::vector<std::string> photos;  ///< one file name per kSuiteSides entry, relative to the project
  GroomLook look;
  int strand_count = 10000;         ///< parameters.growth.strand_count
  double strand_length = 25.0;      ///< parameters.growth.length, cm (what the artist sets)
  std::uint64_t seed = 1;
  std::vector<std::size_t> excluded;  ///< truth strands not to trace (see trace_view)
};

/// The whole project: views (photos, alignments, traced strokes), guide surfaces, growth and
/// render parameters; no template (the suite measures Coif, not its templates). The result
/// passes project::validate. `r_strands`, when given, receives the truth strand of every stroke
/// in document order (surface k: entries 2k and 2k+1). BadInput when no view has a surface.
Result<project::Document> trace_project(const Strands& truth, const head::HeadModel& head,
                                        const PhotoFraming& framing, const ProjectSetup& setup,
                                        const TraceOptions& options = {},
                                        std::vector<std::size_t>* r_strands = nullptr);

/// A length an artist would set for this hair: the median strand length, cm.
double median_strand_length(const Strands& strands);

}  // namespace coif::fidelity
