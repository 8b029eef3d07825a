#include "coif/styling/resample.h"

#include <fmt/format.h>

#include "coif/core/parallel.h"
#include "coif/styling/strand_ops.h"

namespace coif::styling {

Status check(const ResampleParams& p) {
  if (p.points < 2 || p.points > 100000)
    return bad_input(fmt::format("resample: points must be an integer in [2, 100000], found {}", p.points));
  return {};
}

Status resample(Strands& strands, const Mask& mask, const ResampleParams& params) {
  COIF_TRY(check(params));
  COIF_TRY(check_mask(strands, mask, "resample"));
  const std::size_t n = strands.strand_count();
  std::vector<StrandPatch> patches(n);
  parallel_for(0, std::int64_t(n), [&](std::int64_t i) {
    if (!mask[std::size_t(i)]) return;
    StrandPatch& patch = patches[std::size_t(i)];
    resample_polyline(strands.strand_positions(std::size_t(i)), params.points, patch.positions);
    std::vector<double> t(std::size_t(params.points));
    for (int k = 0; k < params.points; ++k) t[std::size_t(k)] = double(k) / double(params.points - 1);
    retaper(strands, std::size_t(i), t, patch);
  });
  strands = assemble(strands, patches);
  return {};
}

}  // namespace coif::styling
