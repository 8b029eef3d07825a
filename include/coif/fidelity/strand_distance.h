#pragma once
// Exact nearest distance from points to a set of strand segments, for the fidelity suite's
// two-way point-to-strand distance. A stateful index (built once per strand set, queried many
// times) plus the deterministic point sampler the distance is averaged over.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/growth/strands.h"

namespace coif::fidelity {

/// Polyline segments of a strand set bucketed in a uniform grid. A segment is cut into pieces no
/// longer than a bucket edge h and listed in the bucket of each piece's midpoint, so every point of
/// it lies within h/2 of a listed midpoint; a query searches rings of buckets around its own until
/// the best distance found is at most the lower bound on everything unvisited, i.e. the answer is
/// exact, not approximate.
class SegmentIndex {
 public:
  /// `strands` must be valid (coif::validate) with at least one strand. The index copies the
  /// segments; the strands may change afterwards.
  static SegmentIndex build(const Strands& strands);

  /// Distance, cm, from q to the nearest point of any segment (a zero-length segment is a point).
  double distance(const glm::dvec3& q) const;

  std::size_t segment_count() const { return segment_count_; }
  double bucket_size() const { return h_; }

 private:
  struct Seg {
    glm::vec3 a, b;
  };
  glm::dvec3 origin_{0.0};
  double h_ = 1.0;
  glm::ivec3 dims_{1};
  std::size_t segment_count_ = 0;
  std::vector<std::uint32_t> start_;  ///< dims.x*dims.y*dims.z + 1 offsets into segs_ (CSR)
  std::vector<Seg> segs_;             ///< segments in bucket order (repeated across buckets)
};

/// Distance from q to the segment [a, b] (a point when a == b).
double point_segment_distance(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b);

/// `count` points on the strands, uniform by arc length over all their segments, from a
/// SplitMix64 stream seeded by `seed` (the same points on every platform and thread count). When
/// every segment has zero length the strand points themselves are drawn uniformly. `strands` must
/// be valid with at least one strand.
std::vector<glm::dvec3> sample_on_strands(const Strands& strands, int count, std::uint64_t seed);

}  // namespace coif::fidelity
