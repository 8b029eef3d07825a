// The segment grid behind the exact point-to-strand distance. A segment is listed in every
// bucket it passes through (found per piece no longer than a bucket, so a long segment costs
// entries in proportion to its length, never to its bounding box). A segment's nearest point
// to a query then lies in a bucket that lists it, so the ring search may stop as soon as the
// best distance is no more than the distance to the nearest unvisited bucket: exact.
#include "coif/fidelity/strand_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <omp.h>

#include "coif/core/parallel.h"

namespace coif::fidelity {
namespace {

/// Squared distance from q to the box [lo, hi] (0 inside).
double box_distance2(const glm::dvec3& q, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 d = glm::max(glm::max(lo - q, q - hi), glm::dvec3(0.0));
  return glm::dot(d, d);
}

/// Squared distance from q to the segment [a, b].
double point_segment_distance2(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double l2 = glm::dot(ab, ab);
  double t = l2 > 0.0 ? glm::dot(q - a, ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const glm::dvec3 d = q - (a + ab * t);
  return glm::dot(d, d);
}

/// The parameter interval [t0, t1] of p(t) = a + t d, t in [0, 1], inside the slab
/// lo <= x <= hi of one axis (inv_d = 1 / d, infinite when d is 0); empty when t0 > t1.
std::pair<double, double> slab(double a, double d, double inv_d, double lo, double hi) {
  if (d == 0.0) return a < lo || a > hi ? std::pair{1.0, 0.0} : std::pair{0.0, 1.0};
  double u = (lo - a) * inv_d, v = (hi - a) * inv_d;
  if (u > v) std::swap(u, v);
  return {std::max(u, 0.0), std::min(v, 1.0)};
}

}  // namespace

double point_segment_distance(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b) {
  return std::sqrt(point_segment_distance2(q, a, b));
}

SegmentIndex SegmentIndex::build(const Strands& strands, double per_bucket) {
  SegmentIndex ix;
  ix.points_ = strands.positions;
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const glm::vec3& p : strands.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  // Segment i runs from point first[i] to first[i] + 1.
  std::vector<std::uint32_t> first;
  first.reserve(strands.positions.size());
  for (std::size_t s = 0; s < strands.strand_count(); ++s)
    for (std::uint32_t i = strands.offsets[s]; i + 1 < strands.offsets[s + 1]; ++i)
      first.push_back(i);
  const std::size_t segments = first.size();
  ix.segment_count_ = segments;

  const glm::dvec3 ext = glm::max(hi - lo, glm::dvec3(1e-6));
  ix.origin_ = lo;
  const double max_buckets = 8.0 * double(segments) + 64.0;
  const auto set_size = [&](double edge) {
    ix.h_ = std::max(edge, 1e-6 * std::max({ext.x, ext.y, ext.z}));
    ix.inv_h_ = 1.0 / ix.h_;
    // Few enough buckets for memory whatever the shape of the extent.
    while (true) {
      ix.dims_ = glm::ivec3(glm::max(glm::dvec3(1.0), glm::ceil(ext / ix.h_)));
      if (double(ix.dims_.x) * ix.dims_.y * ix.dims_.z <= max_buckets) break;
      ix.h_ *= 1.25;
      ix.inv_h_ = 1.0 / ix.h_;
    }
  };
  // Bucket edge: first the extent shared out over the segments; then, since hair fills only a
  // part of its box, rescaled so that a bucket with hair lists about per_bucket segments
  // (estimated from the segments' midpoints; counts grow about as the edge cubed).
  set_size(std::cbrt(ext.x * ext.y * ext.z / double(std::max<std::size_t>(segments, 1))));
  {
    std::vector<std::uint8_t> used(std::size_t(ix.dims_.x) * ix.dims_.y * ix.dims_.z, 0);
    std::size_t count = 0;
    for (std::size_t i = 0; i < segments; ++i) {
      const glm::vec3 m = 0.5f * (ix.points_[first[i]] + ix.points_[first[i] + 1]);
      std::uint8_t& u = used[ix.linear(ix.bucket_of(glm::dvec3(m)))];
      count += u == 0 ? 1 : 0;
      u = 1;
    }
    const double per = double(segments) / double(std::max<std::size_t>(count, 1));
    set_size(ix.h_ * std::clamp(std::cbrt(std::max(per_bucket, 1.0) / per), 0.25, 4.0));
  }
  const double h = ix.h_, pad = 1e-7 * h;

  // The buckets segment i passes through, each once, by its pieces' bounding boxes.
  const auto for_each_bucket = [&](std::size_t i, auto&& fn) {
    const glm::dvec3 a(ix.points_[first[i]]), b(ix.points_[first[i] + 1]);
    const glm::ivec3 ca = ix.bucket_of(glm::min(a, b) - pad), cb = ix.bucket_of(glm::max(a, b) + pad);
    if (ca == cb) {  // the whole segment, padded, inside one bucket
      fn(ix.linear(ca));
      return;
    }
    // Pieces at most a bucket (less both pads) along every axis span at most 2 buckets per axis.
    const glm::dvec3 e = glm::abs(b - a);
    const int pieces = std::max(1, int(std::ceil(std::max({e.x, e.y, e.z}) / (h - 3 * pad))));
    std::size_t seen[32];
    int nseen = 0;
    for (int j = 0; j < pieces; ++j) {
      const glm::dvec3 pa = a + (b - a) * (double(j) / pieces);
      const glm::dvec3 pb = j + 1 == pieces ? b : a + (b - a) * (double(j + 1) / pieces);
      const glm::ivec3 c0 = ix.bucket_of(glm::min(pa, pb) - pad);
      const glm::ivec3 c1 = ix.bucket_of(glm::max(pa, pb) + pad);
      // A piece is no longer than a bucket, so it spans at most 2 buckets per axis: the slab
      // intervals per axis, then their intersection per bucket (the slab test, factored).
      const int spanned = (c1.x > c0.x) + (c1.y > c0.y) + (c1.z > c0.z);
      std::pair<double, double> iv[3][2];
      if (spanned > 1)
        for (int k = 0; k < 3; ++k) {
          const double dk = pb[k] - pa[k], inv = 1.0 / dk;
          for (int m = 0; m <= c1[k] - c0[k] && m < 2; ++m) {
            const double blo = ix.origin_[k] + double(c0[k] + m) * h;
            iv[k][m] = slab(pa[k], dk, inv, blo - pad, blo + h + pad);
          }
        }
      // Spanning one axis only, the piece goes from one bucket into the other: no test needed.
      for (int z = c0.z; z <= c1.z && z <= c0.z + 1; ++z)
        for (int y = c0.y; y <= c1.y && y <= c0.y + 1; ++y)
          for (int x = c0.x; x <= c1.x && x <= c0.x + 1; ++x) {
            const auto& ix_ = iv[0][x - c0.x];
            const auto& iy = iv[1][y - c0.y];
            const auto& iz = iv[2][z - c0.z];
            if (spanned > 1 && std::max({ix_.first, iy.first, iz.first}) >
                                   std::min({ix_.second, iy.second, iz.second}))
              continue;
            const std::size_t bk = ix.linear({x, y, z});
            // Pieces of one segment share buckets at their joints: list the segment once.
            if (std::find(seen, seen + nseen, bk) != seen + nseen) continue;
            if (nseen < 32) seen[nseen++] = bk;
            else nseen = 0;  // a very long segment: forget the oldest, duplicates are harmless
            fn(bk);
          }
    }
  };
  // (bucket, segment) pairs per thread, then a counting sort into CSR. Threads take contiguous
  // blocks of segments, so the layout is the same for any thread count.
  struct Pair {
    std::uint32_t bucket, point;
  };
  std::vector<std::vector<Pair>> per_thread(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    std::vector<Pair>& out = per_thread[std::size_t(omp_get_thread_num())];
    out.reserve(segments / per_thread.size() * 3 / 2);
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < std::int64_t(segments); ++i)
      for_each_bucket(std::size_t(i), [&](std::size_t bk) {
        out.push_back({std::uint32_t(bk), first[std::size_t(i)]});
      });
  }
  // Counting sort, threads in parallel: per-thread counts give each thread its own range in
  // every bucket, after the ranges of the threads before it (the same layout as a serial fill).
  // With many threads and buckets the per-thread counts would outgrow the index itself: then
  // one thread sorts all the lists, in the same order.
  const std::size_t buckets = std::size_t(ix.dims_.x) * ix.dims_.y * ix.dims_.z;
  if (per_thread.size() > 1 && per_thread.size() * buckets > (std::size_t(1) << 24)) {
    for (std::size_t t = 1; t < per_thread.size(); ++t) {
      per_thread[0].insert(per_thread[0].end(), per_thread[t].begin(), per_thread[t].end());
      std::vector<Pair>().swap(per_thread[t]);
    }
    per_thread.resize(1);
  }
  const std::size_t nt = per_thread.size();
  std::vector<std::vector<std::uint32_t>> counts(nt);
  parallel_for(0, std::int64_t(nt), [&](std::int64_t t) {
    counts[std::size_t(t)].assign(buckets, 0);
    for (const Pair& p : per_thread[std::size_t(t)]) ++counts[std::size_t(t)][p.bucket];
  });
  ix.start_.assign(buckets + 1, 0);
  std::uint32_t running = 0;
  for (std::size_t b = 0; b < buckets; ++b) {
    ix.start_[b] = running;
    for (std::size_t t = 0; t < nt; ++t) {
      const std::uint32_t c = counts[t][b];
      counts[t][b] = running;  // now thread t's first slot in bucket b
      running += c;
    }
  }
  ix.start_[buckets] = running;
  ix.segs_.resize(running);
  parallel_for(0, std::int64_t(nt), [&](std::int64_t t) {
    std::vector<std::uint32_t>& at = counts[std::size_t(t)];
    for (const Pair& p : per_thread[std::size_t(t)]) ix.segs_[at[p.bucket]++] = p.point;
  });
  ix.bdims_ = (ix.dims_ + (kBlock - 1)) / kBlock;
  ix.block_used_.assign(std::size_t(ix.bdims_.x) * ix.bdims_.y * ix.bdims_.z, 0);
  for (int z = 0; z < ix.dims_.z; ++z)
    for (int y = 0; y < ix.dims_.y; ++y)
      for (int x = 0; x < ix.dims_.x; ++x) {
        const std::size_t b = ix.linear({x, y, z});
        if (ix.start_[b] == ix.start_[b + 1]) continue;
        const glm::ivec3 k = glm::ivec3(x, y, z) / kBlock;
        ix.block_used_[(std::size_t(k.z) * ix.bdims_.y + k.y) * ix.bdims_.x + k.x] = 1;
      }
  return ix;
}

double SegmentIndex::distance(const glm::dvec3& q) const {
  const glm::ivec3 c = bucket_of(q);
  double best2 = std::numeric_limits<double>::infinity();  // squared: one sqrt per query
  const auto visit = [&](int x, int y, int z) {
    const std::size_t b = linear({x, y, z});
    const std::uint32_t s0 = start_[b], s1 = start_[b + 1];
    if (s0 == s1) return;
    const glm::dvec3 blo = origin_ + glm::dvec3(x, y, z) * h_;
    if (box_distance2(q, blo, blo + h_) >= best2) return;  // nothing in it can be nearer
    for (std::uint32_t i = s0; i < s1; ++i)
      best2 = std::min(best2, point_segment_distance2(q, glm::dvec3(points_[segs_[i]]),
                                                      glm::dvec3(points_[segs_[i] + 1])));
  };
  // The query's own bucket first: its best prunes most of the rest.
  visit(c.x, c.y, c.z);

  // Rings of blocks (kBlock^3 buckets) around the query's block: a block without segments
  // costs one test, so a query far from the strands crosses empty space in big steps.
  const glm::ivec3 cb = c / kBlock;
  const double edge = h_ * kBlock;
  const auto visit_block = [&](int bx, int by, int bz) {
    if (!block_used_[(std::size_t(bz) * bdims_.y + by) * bdims_.x + bx]) return;
    const glm::dvec3 blo = origin_ + glm::dvec3(bx, by, bz) * edge;
    if (box_distance2(q, blo, blo + edge) >= best2) return;
    const glm::ivec3 b0 = glm::ivec3(bx, by, bz) * kBlock;
    const glm::ivec3 b1 = glm::min(b0 + (kBlock - 1), dims_ - 1);
    for (int z = b0.z; z <= b1.z; ++z)
      for (int y = b0.y; y <= b1.y; ++y)
        for (int x = b0.x; x <= b1.x; ++x)
          if (x != c.x || y != c.y || z != c.z) visit(x, y, z);
  };
  const int max_r = std::max({bdims_.x, bdims_.y, bdims_.z});
  for (int r = 0; r <= max_r; ++r) {
    const glm::ivec3 lo = cb - r, hi = cb + r;
    const glm::ivec3 clo = glm::max(lo, glm::ivec3(0)), chi = glm::min(hi, bdims_ - 1);
    // The shell of Chebyshev radius r, clipped to the block grid.
    for (int z = clo.z; z <= chi.z; ++z)
      for (int y = clo.y; y <= chi.y; ++y) {
        if (z == lo.z || z == hi.z || y == lo.y || y == hi.y) {
          for (int x = clo.x; x <= chi.x; ++x) visit_block(x, y, z);
        } else {
          if (lo.x >= 0) visit_block(lo.x, y, z);
          if (hi.x <= bdims_.x - 1 && hi.x != lo.x) visit_block(hi.x, y, z);
        }
      }
    // Every unvisited bucket lies beyond a face of the visited cube that is inside the grid.
    double bound = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (lo[a] > 0) bound = std::min(bound, q[a] - (origin_[a] + lo[a] * edge));
      if (hi[a] < bdims_[a] - 1) bound = std::min(bound, origin_[a] + (hi[a] + 1) * edge - q[a]);
    }
    if (std::isinf(bound) || (bound > 0.0 && best2 <= bound * bound)) break;
  }
  return std::sqrt(best2);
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
