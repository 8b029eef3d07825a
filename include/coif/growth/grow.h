#pragma once
// Growing strands through the 3D orientation field (paper Sec. 5).
//
// Each strand starts at its follicle, lifted `root_offset` cm off the skin along the scalp
// normal (a point on the surface counts as inside the head), takes its first step along the
// field at the root made tangent to the scalp plus `root_lift` times the normal (the paper's
// first step along the bare normal, `first_step_normal`, made hair stand out from the crown and
// the back where no surface lays it down), then steps `step` cm (default half a cell) at a time
// along the field sampled at the current point. The field is a signed root-to-tip direction field where guide surfaces
// and the scalp constrain it, but the smoothing between opposing constraints carries no
// reliable sign, so every sampled direction is flipped to agree with the previous step
// (direction continuity: a strand never folds back on itself).
//
// Obstacles deflect strands instead of ending them (the paper stops at them, which lays hair
// flat where it meets the shoulders and chops it into a blunt line at a pruned region):
//   - the head or body: when a step's segment would cross the body surface, the step is turned
//     into the surface's tangent plane at the crossing (its component into the body removed; a
//     step straight into the skin takes the downhill tangent, gravity projected onto the plane)
//     and its end lifted to `slide_offset` cm above that plane where it would come closer (on
//     convex skin that keeps it as far off the skin; in a crease it may come nearer); on skin
//     other than the scalp a slide more level than 60 degrees from gravity takes the downhill
//     tangent where that is steeper (resting hair is pulled down the slope); and the next
//     step starts in that tangent plane when it points into it. So hair slides over the scalp
//     and the shoulders and falls off their edge as the field leads. The
//     segment test is exact, not the cell approximation: near the body (cells the body's
//     triangles may touch and their neighbours) each step is checked by a ray cast along the
//     segment, unless a lower bound on the distance to the surface (from the distances at the
//     nearest cell centres) shows the step cannot reach it; so no point, and no point of the
//     segments between them, is inside the head or body.
//   - a wall cell (volume::Volume::wall: deleted by pruning or carved by the photo hull) that
//     the step would end in or pass through (a diagonal step can clip a cell's corner; so no
//     segment, and no resampled point, is in a wall cell): the step loses its component into
//     the wall, whose outward normal is estimated from the wall cells around the current cell
//     (then each cell face the step would cross into a wall is removed in turn, and at a
//     clipped corner the step's smallest component that carries it there). The field solve
//     already treats walls as no-flux, so the field runs along them; this keeps strands out of
//     them where sampling blurs that.
// A deflected step is tried again, up to 4 times; a strand ends at an obstacle only when it
// cannot make progress: no deflection gives a free step, or after a deflection it is less than
// a quarter of its last 8 steps' path from where it was 8 steps ago (caught in a crease), or it
// has slid more than 5 cells along walls it met within 30 degrees of head-on (a face hair ends
// at, such as the photo hull's bottom, rather than one it flows along: the field runs into it,
// and sliding on would spread the hair over it as a flat shelf; 5 cells let a strand that meets
// a pruned block's top within 5 cells of its edge slip past it and fall beside it). Otherwise a
// strand ends at its target length (the last step is shortened to end exactly) or the volume's
// edge (the next point would leave the grid's box).
//
// The target length is length * length_map(uv) * (1 - length_jitter * u), u uniform in [0, 1)
// drawn per follicle from the seed (length_jitter_factor): the ends of hair grown to its length
// are feathered over the last length_jitter fraction, not a plane; `length` is the longest.
// A strand that ends stuck at a wall (head-on into the photo hull's or a pruned region's face)
// is cut back by its own second draw of up to length_jitter of that length, so ends at a wall
// are feathered too, not a copy of the wall's surface.
//
// Then the polyline is resampled to `points_per_strand` points (resample.h) and given radii
// tapered linearly from root_radius to tip_radius.
//
// Deterministic (the jitter is a function of the seed and the follicle's index; follicle order
// is kept) and parallel over strands.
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
  /// The first step is normalize(t + root_lift * n): t the field at the root projected onto
  /// the scalp's tangent plane (else the downhill tangent, else n), n the normal. >= 0; the
  /// pipeline passes the scalp constraint's lift (volume::ScalpFlowOptions::lift).
  double root_lift = 0.6;
  /// The paper's first step along the bare normal instead (baselines and tests).
  bool first_step_normal = false;
  /// Height above the skin a point that slid along the body is kept at, cm, > 0 (a strand
  /// lying on skin, with room for its ribbon's shading); at most a quarter step is used.
  double slide_offset = 0.1;
  /// Per-strand length jitter, a fraction in [0, 1): each target length is shortened by up to
  /// this much (uniformly), so ends grown to length are feathered. 0 = every strand exactly
  /// `length` (times the map).
  double length_jitter = 0.12;
  /// Seed of the length jitter (the project's growth seed).
  std::uint64_t seed = 1;
  /// Obstacles deflect strands (above). false: the paper's rule, a strand ends at the first
  /// step that would enter a wall cell or cross the body (the baseline of tests and benchmarks).
  bool deflect = true;
};

/// The factor in [1 - length_jitter, 1] that follicle `index`'s target length is multiplied by
/// (its own random stream of `seed`, independent of the follicle sampling's).
double length_jitter_factor(const GrowOptions& options, std::uint64_t index);
/// The fraction in [0, length_jitter) of follicle `index`'s full length (before the jitter)
/// that its strand is cut back by when it ends stuck at a wall (the next draw of the same
/// stream): ends at a wall are feathered like ends at the length.
double wall_trim_fraction(const GrowOptions& options, std::uint64_t index);

/// Why strands stopped, and sizes, for reports and tests.
struct GrowStats {
  std::int64_t strands = 0;         ///< strands output
  std::int64_t points = 0;          ///< points output
  std::int64_t steps = 0;           ///< growth steps taken, all strands
  std::int64_t stopped_length = 0;  ///< reached the target length
  std::int64_t stopped_edge = 0;    ///< would have left the volume
  std::int64_t stopped_wall = 0;    ///< stuck at a wall (deleted or carved cells)
  std::int64_t stopped_body = 0;    ///< stuck against the head or body
  std::int64_t slid_body = 0;       ///< strands deflected by the body at least once
  std::int64_t slid_wall = 0;       ///< strands deflected by a wall at least once
  std::int64_t slide_steps = 0;     ///< steps taken after a deflection, all strands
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

/// Why one strand stopped growing (Wall and Body: stuck there, see above).
enum class GrowStop : std::uint8_t { Length, Edge, Wall, Body };

/// One strand as the growth rule traced it: points resampled to points_per_strand (or every
/// step when that is 0) and their radii tapered root to tip.
struct GrownStrand {
  std::vector<glm::vec3> points;
  std::vector<float> radius;
  double length = 0;            ///< cm travelled
  GrowStop stop = GrowStop::Length;
  std::int64_t steps = 0;       ///< steps taken
  std::int64_t body_tests = 0;  ///< segment ray casts against the body
  std::int64_t slide_steps = 0; ///< steps taken after a deflection
  bool slid_body = false, slid_wall = false;   ///< deflected at least once by each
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

  /// Grows the strand of `follicle` to `target_length` cm (the length map already applied);
  /// a strand that ends stuck at a wall is cut back by `wall_trim` cm (keeping at least one
  /// step). nullopt when it cannot grow at all: a target of 0 (bald), a root outside the
  /// volume, in a wall cell or inside the body, or blocked at its first step.
  std::optional<GrownStrand> grow(const Follicle& follicle, double target_length,
                                  double wall_trim = 0.0) const;

  const GrowOptions& options() const { return options_; }

 private:
  StrandGrower(const head::HeadModel& head, const volume::Volume& volume,
               const field::OrientationField& field, const GrowOptions& options);
  /// The first step's direction from `root` (GrowOptions::root_lift, first_step_normal).
  glm::dvec3 first_direction(const Follicle& follicle, const glm::dvec3& root) const;
  const head::HeadModel* head_;
  const volume::Volume* volume_;
  const field::OrientationField* field_;
  GrowOptions options_;
  double step_ = 0;
  double slide_offset_ = 0;          ///< options.slide_offset, at most a quarter step
  std::vector<std::uint8_t> near_;   ///< per cell: a step starting here may meet the body
  std::vector<float> centre_dist_;   ///< per near cell: distance of its centre to the body
};

}  // namespace coif::growth
