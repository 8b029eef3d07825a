#pragma once
// What every groom file shares (private to src/fidelity): roots on the scalp, clumps, the
// parallel build of all strands from a per-strand plan, and a few steering terms.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/fidelity/drape.h"
#include "coif/fidelity/groom.h"
#include "coif/growth/follicles.h"
#include "coif/head/head_model.h"

namespace coif::fidelity::style {

struct Root {
  glm::dvec3 point{0.0};
  glm::dvec3 normal{0.0};
  glm::dvec2 uv{0.0};     ///< scalp uv (u 0.5 front, 0.75 subject's left; v 0 crown, 1 hairline)
  /// Azimuth about the scalp centre, radians: 0 front, +pi/2 subject's left (+x), +-pi back.
  double azimuth = 0;
};

/// `count` roots on the canonical scalp, jittered by area (growth::sample_follicles).
Result<std::vector<Root>> sample_roots(const head::HeadModel& head, int count, std::uint64_t seed);

/// Everything a plan may draw at random: the strand's own stream and its clump's (shared by
/// the strands of one clump, so they curl and end together).
struct Draws {
  growth::RandomStream strand;
  growth::RandomStream clump;
  double uniform() { return strand.uniform(); }
  double clump_uniform() { return clump.uniform(); }
};

using PlanFn = std::function<DrapePlan(const Root& root, Draws& draws)>;
/// Optional second phase after drape(), e.g. a bun's coil; may append to or rewrite the polyline.
using FinishFn = std::function<void(const Root& root, Draws& draws, std::vector<glm::dvec3>& r_polyline)>;

struct ClumpOptions {
  int strands_per_clump = 40;  ///< clumps = strands / this (>= 1)
  /// Pull toward the clump's guide at the tip, w(t) = strength * t^exponent along the strand's
  /// arc-length fraction t (0 at the root): tips gather, roots stay spread.
  double strength = 0.55;
  double exponent = 1.6;
};

/// Builds the groom: samples roots, assigns each to its nearest clump centre, drapes every
/// strand from its plan (in parallel; per-strand streams keep it deterministic), pulls members
/// toward their clump's guide, pushes everything out of the body and resamples to
/// `points_per_strand`.
Result<Strands> build(const head::HeadModel& head, const GroomOptions& options,
                      int points_per_strand, const PlanFn& plan, const ClumpOptions& clumps,
                      const FinishFn& finish = {});

/// Tangent-plane component of v at a body point with normal n.
glm::dvec3 tangential(const glm::dvec3& v, const glm::dvec3& n);
/// Smoothstep of x over [a, b].
double smoothstep(double a, double b, double x);

/// Gravity plus a lateral comb away from a part line at x = part_x (on top of the head), fading
/// with height below `fade_top`..`fade_bottom`, and a push to the back for roots near the front
/// hairline (so the face stays clear): the steer of parted styles.
glm::dvec3 parted_comb(const glm::dvec3& p, double part_x, double lateral, double back,
                       double front_weight);

/// A unit vector perpendicular to `axis`.
glm::dvec3 any_perpendicular(const glm::dvec3& axis);

}  // namespace coif::fidelity::style

namespace coif::fidelity::style {

/// First phase of gathered styles (ponytail, bun): the strand combs tightly over the scalp
/// toward the tie point and stops within `reach` cm of it.
DrapePlan gather_plan(const Root& root, const glm::dvec3& tie, double reach);

/// Every groom's generate function (one file each under src/fidelity/grooms/).
Result<Strands> chin_bob(const head::HeadModel& head, const GroomOptions& options);
Result<Strands> long_layered(const head::HeadModel& head, const GroomOptions& options);
Result<Strands> ponytail(const head::HeadModel& head, const GroomOptions& options);
Result<Strands> shoulder_curly(const head::HeadModel& head, const GroomOptions& options);
Result<Strands> short_crop(const head::HeadModel& head, const GroomOptions& options);
Result<Strands> side_swept(const head::HeadModel& head, const GroomOptions& options);
Result<Strands> bun(const head::HeadModel& head, const GroomOptions& options);

}  // namespace coif::fidelity::style
