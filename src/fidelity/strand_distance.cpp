// The segment grid behind the exact point-to-strand distance. Why pieces and midpoints: listing a
// segment in every bucket its bounding box touches makes long diagonal segments cost many
// entries, and listing it once (at its midpoint) makes one long segment loosen the search bound
// for every query. Pieces no longer than a bucket keep both costs bounded.
#include "coif/fidelity/strand_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "coif/core/parallel.h"

namespace coif::fidelity {

double point_segment_distance(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double l2 = glm::dot(ab, ab);
  double t = l2 > 0.0 ? glm::dot(q - a, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return glm::length(q - (a + ab * t));
}

SegmentIndex SegmentIndex::build(const Strands& strands) {
  SegmentIndex ix;
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const glm::vec3& p : strands.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  double total_len = 0.0;
  std::size_t segments = 0;
  for (std::size_t s = 0; s < strands.strand_count(); ++s) {
    const auto pts = strands.strand_positions(s);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      total_len += glm::length(glm::dvec3(pts[i + 1]) - glm::dvec3(pts[i]));
    segments += pts.size() - 1;
  }
  ix.segment_count_ = segments;

  // Bucket edge: about one segment long, but no finer than the extent shared out over the
  // segments (a cloud of tiny segments would otherwise ask for billions of buckets).
  const glm::dvec3 ext = glm::max(hi - lo, glm::dvec3(1e-6));
  const double mean_len = segments > 0 ? total_len / double(segments) : 0.0;
  double h = std::max(mean_len, std::cbrt(ext.x * ext.y * ext.z / double(std::max<std::size_t>(segments, 1))));
  h = std::max(h, 1e-6 * std::max({ext.x, ext.y, ext.z}));
  const auto dims_for = [&](double edge) {
    return glm::ivec3(glm::max(glm::dvec3(1.0), glm::ceil(ext / edge)));
  };
  // Keep the bucket array within a few entries per segment whatever the shape of the extent.
  const double max_buckets = 4.0 * double(segments) + 64.0;
  while (true) {
    const glm::ivec3 d = dims_for(h);
    if (double(d.x) * d.y * d.z <= max_buckets) break;
    h *= 1.25;
  }
  ix.h_ = h;
  ix.origin_ = lo;
  ix.dims_ = dims_for(h);
  const std::size_t buckets = std::size_t(ix.dims_.x) * ix.dims_.y * ix.dims_.z;

  const auto bucket_of = [&](const glm::dvec3& p) {
    const glm::ivec3 c(glm::clamp(glm::floor((p - ix.origin_) / ix.h_), glm::dvec3(0.0),
                                  glm::dvec3(ix.dims_ - 1)));
    return (std::size_t(c.z) * ix.dims_.y + c.y) * ix.dims_.x + c.x;
  };
  // Two passes over the pieces (count, then fill) make the CSR without per-bucket vectors.
  const auto for_each_piece = [&](auto&& fn) {
    for (std::size_t s = 0; s < strands.strand_count(); ++s) {
      const auto pts = strands.strand_positions(s);
      for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        const glm::dvec3 a(pts[i]), b(pts[i + 1]);
        const int k = std::max(1, int(std::ceil(glm::length(b - a) / h)));
        std::size_t last = std::numeric_limits<std::size_t>::max();
        for (int j = 0; j < k; ++j) {
          const std::size_t bk = bucket_of(a + (b - a) * ((double(j) + 0.5) / double(k)));
          if (bk != last) fn(bk, pts[i], pts[i + 1]);  // a segment once per bucket in a row
          last = bk;
        }
      }
    }
  };
  ix.start_.assign(buckets + 1, 0);
  for_each_piece([&](std::size_t bk, const glm::vec3&, const glm::vec3&) { ++ix.start_[bk + 1]; });
  for (std::size_t b = 0; b < buckets; ++b) ix.start_[b + 1] += ix.start_[b];
  ix.segs_.resize(ix.start_.back());
  std::vector<std::uint32_t> fill(ix.start_.begin(), ix.start_.end() - 1);
  for_each_piece([&](std::size_t bk, const glm::vec3& a, const glm::vec3& b) {
    ix.segs_[fill[bk]++] = {a, b};
  });
  return ix;
}

double SegmentIndex::distance(const glm::dvec3& q) const {
  // Clamped as doubles: a far query must not overflow the int conversion.
  const glm::ivec3 c(glm::clamp(glm::floor((q - origin_) / h_), glm::dvec3(0.0),
                                glm::dvec3(dims_ - 1)));
  double best = std::numeric_limits<double>::infinity();
  const auto visit = [&](int x, int y, int z) {
    const std::size_t b = (std::size_t(z) * dims_.y + y) * dims_.x + x;
    for (std::uint32_t i = start_[b]; i < start_[b + 1]; ++i)
      best = std::min(best, point_segment_distance(q, glm::dvec3(segs_[i].a), glm::dvec3(segs_[i].b)));
  };
  const int max_r = std::max({dims_.x, dims_.y, dims_.z});
  for (int r = 0; r <= max_r; ++r) {
    const glm::ivec3 lo = c - r, hi = c + r;
    const glm::ivec3 clo = glm::max(lo, glm::ivec3(0)), chi = glm::min(hi, dims_ - 1);
    // The shell of Chebyshev radius r, clipped to the grid.
    for (int z = clo.z; z <= chi.z; ++z)
      for (int y = clo.y; y <= chi.y; ++y) {
        const bool face = z == lo.z || z == hi.z || y == lo.y || y == hi.y;
        if (face) {
          for (int x = clo.x; x <= chi.x; ++x) visit(x, y, z);
        } else {
          if (lo.x >= 0) visit(lo.x, y, z);
          if (hi.x <= dims_.x - 1 && hi.x != lo.x) visit(hi.x, y, z);
        }
      }
    // Everything unvisited lies beyond a face of the cube that is still inside the grid; any
    // point of a segment is within h/2 of a listed piece midpoint, hence the h/2 slack.
    double bound = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (lo[a] > 0) bound = std::min(bound, q[a] - (origin_[a] + lo[a] * h_));
      if (hi[a] < dims_[a] - 1) bound = std::min(bound, origin_[a] + (hi[a] + 1) * h_ - q[a]);
    }
    if (std::isinf(bound) || best <= bound - 0.5 * h_) break;
  }
  return best;
}

std::vector<glm::dvec3> sample_on_strands(const Strands& strands, int count, std::uint64_t seed) {
  // SplitMix64 (Steele et al. 2014): fixed output on every platform, unlike std::distributions.
  std::uint64_t state = seed;
  const auto next = [&state]() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const auto uniform = [&]() { return double(next() >> 11) * 0x1.0p-53; };  // [0, 1)

  std::vector<std::uint32_t> seg_start;  // point index of each segment's first point
  std::vector<double> cumulative{0.0};
  for (std::size_t s = 0; s < strands.strand_count(); ++s)
    for (std::uint32_t i = strands.offsets[s]; i + 1 < strands.offsets[s + 1]; ++i) {
      seg_start.push_back(i);
      cumulative.push_back(cumulative.back() + glm::length(glm::dvec3(strands.positions[i + 1]) -
                                                           glm::dvec3(strands.positions[i])));
    }
  std::vector<glm::dvec3> out;
  out.reserve(std::size_t(std::max(count, 0)));
  const double total = cumulative.back();
  for (int n = 0; n < count; ++n) {
    if (!(total > 0.0)) {
      out.push_back(glm::dvec3(strands.positions[std::size_t(uniform() * double(strands.positions.size()))]));
      continue;
    }
    const double u = uniform() * total;
    // The segment whose length interval holds u; zero-length segments have empty intervals.
    std::size_t s = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), u) -
                                cumulative.begin()) - 1;
    s = std::min(s, seg_start.size() - 1);
    const double len = cumulative[s + 1] - cumulative[s];
    const double t = len > 0.0 ? std::clamp((u - cumulative[s]) / len, 0.0, 1.0) : 0.0;
    const glm::dvec3 a(strands.positions[seg_start[s]]), b(strands.positions[seg_start[s] + 1]);
    out.push_back(a + (b - a) * t);
  }
  return out;
}

}  // namespace coif::fidelity
