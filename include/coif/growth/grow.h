#pragma once
// Growing strands through the 3D orientation field (paper Sec. 5).
//
// Each strand starts at its follicle, lifted `root_offset` cm off the skin along the scalp
// normal (a point on the surface counts as inside the head), takes its first step along the
// scalp normal, then steps `step` cm (default half a cell) at a time along the field sampled at
// the current point. The field is a signed root-to-tip direction field where guide surfaces
// and the scalp constrain it, but skin constraints (gravity x normal) and the smoothing between
// opposing constraints carry no reliable sign, so every sampled direction is flipped to agree
// with the previous step (direction continuity: a strand never folds back on itself).
// A strand stops, the offending step not taken, at the first of:
//   - its target length (length * length_map(uv); the last step is shortened to end exactly);
//   - the volume's edge (the next point would leave the grid's box);
//   - a cell the user deleted (volume pruning edits);
//   - the head or body: the step's segment would cross the body surface. This is exact, not
//     the cell approximation: near the body (cells the body's triangles may touch and their
//     neighbours) each step is checked by a ray cast along the segment, unless a lower bound
//     on the distance to the surface (from the distances at the nearest cell centres) shows
//     the step cannot reach it; so no point, and no point of the segments between them, is
//     inside the head or body. Points in a Body cell (centre inside) that are themselves
//     outside are kept.
// Then the polyline is resampled to `points_per_strand` points (resample.h) and given radii
// tapered linearly from root_radius to tip_radius.
//
// Deterministic (no randomness here; follicle order is kept) and parallel over strands.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "coif/core/progress.h"
#include "coif/core/result.h"
#include "coif/field/orientation_field.h"
#include "coif/growth/follicles.h"
#include "coif/growth/scalar_map.h"
#include "coif/growth/strands.h"
#include "coif/head/head_model.h"
#include "coif/volume/volume.h"

namespace coif::growth {

/// How the field is read between cell centres.
enum class FieldSampling : std::uint8_t {
  /// The paper's rule: Gaussian-weighted average of the 3x3x3 cells around the point
  /// (field::sample_neighbourhood); smoother, the default.
  Neighbourhood,
  /// Trilinear interpolation of the 8 nearest cell centres (field::sample); cheaper and
  /// follows the field more tightly.
  Trilinear,
};

/// The field's direction at p (cm) by the chosen rule: the same values as
/// field::sample_neighbourhood / field::sample (the neighbourhood evaluated with separable
/// Gaussian weights, 9 exponentials instead of 27, since it is most of growth's time).
glm::dvec3 sample_direction(const field::OrientationField& field, const glm::dvec3& p,
                            FieldSampling sampling);

struct GrowOptions {
  double length = 25.0;          ///< target length where the length map is 1, cm, > 0
  double step = 0.0;             ///< cm per step; 0 = half the field's cell size
  FieldSampling sampling = FieldSampling::Neighbourhood;
  /// Points of every output strand (>= 2); 0 keeps the raw growth polyline (one point per
  /// step), for tests and for styling tools that resample themselves.
  int points_per_strand = 32;
  double root_radius = 0.006;    ///< cm, >= 0
  double tip_radius = 0.002;     ///< cm, >= 0
  /// Height of the root above the skin along the normal, cm, > 0 (see above).
  double root_offset = 0.005;
};

/// Why strands stopped, and sizes, for reports and tests.
struct GrowStats {
  std::int64_t strands = 0;         ///< strands output
  std::int64_t points = 0;          ///< points output
  std::int64_t steps = 0;           ///< growth steps taken, all strands
  std::int64_t stopped_length = 0;  ///< reached the target length
  std::int64_t stopped_edge = 0;    ///< would have left the volume
  std::int64_t stopped_deleted = 0; ///< would have entered a deleted cell
  std::int64_t stopped_body = 0;    ///< would have crossed into the head or body
  std::int64_t dropped = 0;         ///< follicles that gave no strand: blocked at the first step,
                                    ///< root outside the volume or inside the body
  std::int64_t bald = 0;            ///< follicles where the length map is 0 (no strand)
  std::int64_t body_tests = 0;      ///< segment ray casts against the body
  double mean_length = 0;           ///< cm, of the output strands
};

/// Grows one strand per follicle. `volume` and `field` must share one grid (the field is solved
/// from the volume). BadInput for options out of range; Internal for mismatched grids.
Result<Strands> grow_strands(const head::HeadModel& head, const volume::Volume& volume,
                             const field::OrientationField& field,
                             std::span<const Follicle> follicles, const ScalarMap& length_map,
                             const GrowOptions& options, GrowStats* r_stats = nullptr,
                             Progress& progress = null_progress());

/// Why one strand stopped growing.
enum class GrowStop : std::uint8_t { Length, Edge, Deleted, Body };

/// One strand as the growth rule traced it: points resampled to points_per_strand (or every
/// step when that is 0) and their radii tapered root to tip.
struct GrownStrand {
  std::vector<glm::vec3> points;
  std::vector<float> radius;
  double length = 0;            ///< cm travelled
  GrowStop stop = GrowStop::Length;
  std::int64_t steps = 0;       ///< steps taken
  std::int64_t body_tests = 0;  ///< segment ray casts against the body
};

/// The growth rule above for one follicle at a time, with the tables of cells near the body
/// and their distances computed once. grow_strands uses it for every follicle; the density
/// styling tool uses it for the strands it adds, so they grow exactly like the others.
/// Keeps references to head, volume and field: they must outlive it. grow() is thread-safe.
class StrandGrower {
 public:
  /// BadInput for options out of range; Internal when field and volume grids differ.
  static Result<StrandGrower> create(const head::HeadModel& head, const volume::Volume& volume,
                                     const field::OrientationField& field,
                                     const GrowOptions& options);

  /// Grows the strand of `follicle` to `target_length` cm (the length map already applied).
  /// nullopt when it cannot grow at all: a target of 0 (bald), a root outside the volume, in
  /// a deleted cell or inside the body, or blocked at its first step.
  std::optional<GrownStrand> grow(const Follicle& follicle, double target_length) const;

  const GrowOptions& options() const { return options_; }

 private:
  StrandGrower(const head::HeadModel& head, const volume::Volume& volume,
               const field::OrientationField& field, const GrowOptions& options);
  const head::HeadModel* head_;
  const volume::Volume* volume_;
  const field::OrientationField* field_;
  GrowOptions options_;
  double step_ = 0;
  std::vector<std::uint8_t> near_;   ///< per cell: a step starting here may meet the body
  std::vector<float> centre_dist_;   ///< per near cell: distance of its centre to the body
};

}  // namespace coif::growth
