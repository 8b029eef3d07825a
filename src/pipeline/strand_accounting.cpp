#include "coif/pipeline/strand_accounting.h"

#include <vector>

#include <fmt/format.h>

namespace coif::pipeline {

namespace {

double size_of(const StageReport& r, std::string_view key) {
  for (const auto& [k, v] : r.sizes)
    if (k == key) return v;
  return 0.0;
}

}  // namespace

StrandAccounting account_strands(std::span<const StageReport> reports, std::int64_t asked) {
  StrandAccounting a;
  a.asked = asked;
  for (const StageReport& r : reports) {
    if (r.stage == PipelineStage::Growth) {
      a.follicles = std::int64_t(size_of(r, "follicles"));
      a.grown = std::int64_t(size_of(r, "strands"));
      a.bald = std::int64_t(size_of(r, "bald"));
      // The report's "dropped" counts bald roots too.
      a.dropped_root = std::max<std::int64_t>(0, std::int64_t(size_of(r, "dropped")) - a.bald);
      a.at_length = std::int64_t(size_of(r, "stopped_length"));
      a.at_edge = std::int64_t(size_of(r, "stopped_edge"));
      a.at_wall = std::int64_t(size_of(r, "stopped_wall"));
      a.at_body = std::int64_t(size_of(r, "stopped_body"));
    } else if (r.stage == PipelineStage::Styling) {
      a.styled = std::int64_t(size_of(r, "strands"));
    }
  }
  return a;
}

std::string describe_strands(const StrandAccounting& a) {
  std::vector<std::string> lost;
  if (a.asked > a.follicles)
    lost.push_back(fmt::format("{} roots not placed (the density map)", a.asked - a.follicles));
  if (a.dropped_root > 0)
    lost.push_back(fmt::format("{} roots dropped (inside the body, outside the volume or blocked "
                               "at the first step)",
                               a.dropped_root));
  if (a.bald > 0) lost.push_back(fmt::format("{} roots bald (length map 0)", a.bald));
  if (a.removed_by_styling() > 0)
    lost.push_back(fmt::format("{} removed by styling", a.removed_by_styling()));
  std::string s = fmt::format("{} of {} strands", a.styled, a.asked);
  for (std::size_t i = 0; i < lost.size(); ++i) s += (i == 0 ? ": " : ", ") + lost[i];
  std::vector<std::string> ends;
  if (a.at_length > 0) ends.push_back(fmt::format("at their length {}", a.at_length));
  if (a.at_edge > 0) ends.push_back(fmt::format("at the volume's edge {} (they would have left it)", a.at_edge));
  if (a.at_wall > 0) ends.push_back(fmt::format("stuck at a wall {} (pruned or outside the photo hull)", a.at_wall));
  if (a.at_body > 0) ends.push_back(fmt::format("stuck on the body {}", a.at_body));
  for (std::size_t i = 0; i < ends.size(); ++i)
    s += (i == 0 ? "; grown strands ended " : ", ") + ends[i];
  return s;
}

}  // namespace coif::pipeline
