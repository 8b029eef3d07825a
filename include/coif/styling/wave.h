#pragma once
// Coherent waves (issue #18 item 4): a planar sine offset across each selected strand whose
// phase follows the root's position, so neighbouring strands wave in step as real wavy hair
// does (the curl tool gives every strand its own random phase: a frizz, not waves).
//
// At arc length x along the original strand (centreline C, unit tangent T):
//   P(x) = C(x) + b(x) amplitude sin(phi(x)) side(x),
//   phi(x) = 2 pi x / period + theta,
//   theta  = -2 pi (root . band_axis) / period + 2 pi spread (u - 1/2),
// u uniform in [0, 1) per strand from the seed, b(x) = smoothstep(0, root_blend, x) so the root
// stays on the scalp and leaves it along its own direction. With band_axis = +y (the default)
// and hair that hangs from its root, x ~ root.y - y, so phi ~ -2 pi y / period: the crests line
// up at the same height on every strand (horizontal bands). band_axis = 0 puts every strand in
// step by arc length instead. spread widens the phase difference between neighbours: 0 is
// perfectly in step, 1 is any phase.
//
// side(x) = normalize(T(x) x out(x)), out(x) = normalize(C(x) - centre), centre the mean root
// of the selected strands (inside the head): the offset lies in the hair's own layer (across
// the sheet, not out of it), so the waves show in the photos' 2D orientation and neighbouring
// strands, whose T and out agree, share the side direction too. Where T is parallel to out
// (hair standing straight out from the centre) the previous point's side is kept.
//
// Length: a sine of amplitude a and period p is longer than its axis by about
// sqrt(1 + (2 pi a / p)^2) on average; with preserve_length (default) the wavy curve is cut at
// the strand's original length, so a wavy strand hangs shorter than a straight one of the same
// length, as real hair does. The result has max(n, min(max_points, ceil(L / period *
// samples_per_period) + 1)) points evenly spaced by arc length; radius and colour re-tapered.
#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/styling/selection.h"

namespace coif::styling {

struct WaveParams {
  double period = 4.0;               ///< cm of hair per wave, > 0
  double amplitude = 0.6;            ///< cm, >= 0, at most period
  double spread = 0.0;               ///< random phase spread per strand, in waves, [0, 1]
  glm::dvec3 band_axis{0.0, 1.0, 0.0};  ///< phase gradient over root positions (unit or 0)
  double root_blend = 1.0;           ///< cm over which the offset grows from 0, >= 0
  bool preserve_length = true;       ///< cut the wavy curve at the original length
  int samples_per_period = 12;       ///< 4..1000
  int max_points = 1024;             ///< 2..100000
  std::uint64_t seed = 1;
};

Status check(const WaveParams& params);

/// theta of strand `strand` whose root is `root` (radians, the phase at the root).
double wave_phase(const WaveParams& params, const glm::dvec3& root, std::size_t strand);

Status wave(Strands& strands, const Mask& mask, const WaveParams& params);

}  // namespace coif::styling
