#pragma once
// Exact nearest distance from points to a set of strand segments, for the fidelity suite's
// two-way point-to-strand distance. A stateful index (built once per strand set, queried many
// times) plus the deterministic point sampler the distance is averaged over.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "coif/growth/strands.h"

namespace coif::fidelity {

/// Polyline segments of a strand set bucketed in a uniform grid: a segment is listed in every
/// bucket it passes through. A query searches rings of blocks (4^3 buckets, so empty space is
/// crossed in big steps) around its own, skipping blocks and buckets farther than the best so
/// far, until the best distance found is at most the distance to every unvisited bucket: the
/// answer is exact, not approximate.
class SegmentIndex {
 public:
  /// `strands` must have consistent offsets and positions and at least one strand (radii are not
  /// read). The index copies the
  /// points; the strands may change afterwards. per_bucket: about how many segments a bucket
  /// with hair lists (larger: a faster build, slower queries); any value gives exact answers.
  static SegmentIndex build(const Strands& strands, double per_bucket = 12.0);

  /// Distance, cm, from q to the nearest point of any segment (a zero-length segment is a point).
  double distance(const glm::dvec3& q) const;

  std::size_t segment_count() const { return segment_count_; }
  double bucket_size() const { return h_; }

 private:
  /// The bucket holding p, clamped to the grid (as doubles: a far query must not overflow the
  /// int conversion).
  glm::ivec3 bucket_of(const glm::dvec3& p) const {
    glm::ivec3 c;
    for (int a = 0; a < 3; ++a) {
      const double f = (p[a] - origin_[a]) * inv_h_;
      c[a] = f <= 0.0 ? 0 : f >= double(dims_[a] - 1) ? dims_[a] - 1 : int(f);
    }
    return c;
  }
  std::size_t linear(const glm::ivec3& c) const {
    return (std::size_t(c.z) * std::size_t(dims_.y) + std::size_t(c.y)) * std::size_t(dims_.x) +
           std::size_t(c.x);
  }

  glm::dvec3 origin_{0.0};
  double h_ = 1.0, inv_h_ = 1.0;
  glm::ivec3 dims_{1};
  std::size_t segment_count_ = 0;
  std::vector<glm::vec3> points_;     ///< the strands' points; segment p runs p to p + 1
  std::vector<std::uint32_t> start_;  ///< dims.x*dims.y*dims.z + 1 offsets into segs_ (CSR)
  std::vector<std::uint32_t> segs_;   ///< first points of the segments, in bucket order
  static constexpr int kBlock = 4;     ///< buckets per block edge (the coarse level)
  glm::ivec3 bdims_{1};
  std::vector<std::uint8_t> block_used_;  ///< per block: whether any of its buckets lists a segment
};

/// Distance from q to the segment [a, b] (a point when a == b).
double point_segment_distance(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b);

/// `count` points on the strands, uniform by arc length over all their segments, from a
/// SplitMix64 stream seeded by `seed` (the same points on every platform and thread count). When
/// every segment has zero length the strand points themselves are drawn uniformly. `strands` must
/// have consistent offsets and positions and at least one strand.
std::vector<glm::dvec3> sample_on_strands(const Strands& strands, int count, std::uint64_t seed);

}  // namespace coif::fidelity
