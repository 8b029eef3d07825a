#include "coif/tools/selection_set.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace coif::tools {

SelectOp select_op(Modifiers m) {
  if (m.ctrl) return SelectOp::Subtract;
  if (m.shift) return SelectOp::Add;
  return SelectOp::Replace;
}

void SelectionSet::apply(SelectOp op, project::Selection region, std::optional<glm::dvec4> near_side) {
  if (op == SelectOp::Invert) return invert();
  if (terms_.empty() && op == SelectOp::Subtract) return;
  if (terms_.empty() || op == SelectOp::Replace) {
    terms_.clear();
    op = SelectOp::Replace;
  }
  terms_.push_back({op, std::move(region), near_side});
  ++version_;
}

void SelectionSet::select_all() {
  terms_.clear();
  terms_.push_back({SelectOp::Replace, project::Selection{}, std::nullopt});  // kind All
  ++version_;
}

void SelectionSet::select_none() {
  terms_.clear();
  ++version_;
}

void SelectionSet::invert() {
  if (terms_.empty()) return select_all();
  if (terms_.back().op == SelectOp::Invert) terms_.pop_back();
  else terms_.push_back({SelectOp::Invert, project::Selection{}, std::nullopt});
  ++version_;
}

void SelectionSet::assign(const project::Selection& selection) {
  terms_.clear();
  // A stored "none" selects nothing (inverted: everything): keep the set empty for the former.
  if (!(selection.kind == project::SelectionKind::None && !selection.invert))
    terms_.push_back({SelectOp::Replace, selection, std::nullopt});
  ++version_;
}

bool SelectionSet::is_single_region() const {
  if (terms_.empty()) return true;
  const bool one = terms_.size() == 1 || (terms_.size() == 2 && terms_[1].op == SelectOp::Invert);
  return one && !terms_[0].near_side;
}

Result<styling::Mask> SelectionSet::evaluate(const Strands& strands, const head::HeadModel* head) const {
  styling::Mask mask = styling::select_none(strands);
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    const SelectionTerm& term = terms_[t];
    if (term.op == SelectOp::Invert) {
      styling::invert(mask);
      continue;
    }
    auto m = styling::select(strands, styling::from_project(term.region), head, fmt::format("selection[{}]", t));
    if (!m) return m.error();
    if (term.near_side) {
      const glm::dvec3 n(*term.near_side);
      for (std::size_t s = 0; s < strands.strand_count(); ++s) {
        const glm::dvec3 root(strands.positions[strands.offsets[s]]);
        if (glm::dot(n, root) + term.near_side->w < 0.0) (*m)[s] = 0;
      }
    }
    for (std::size_t s = 0; s < mask.size(); ++s) {
      switch (term.op) {
        case SelectOp::Replace: mask[s] = (*m)[s]; break;
        case SelectOp::Add: mask[s] = mask[s] | (*m)[s]; break;
        case SelectOp::Subtract: mask[s] = (*m)[s] ? 0 : mask[s]; break;
        case SelectOp::Invert: break;
      }
    }
  }
  return mask;
}

project::Selection SelectionSet::to_project(const styling::Mask& mask) const {
  project::Selection out;
  if (terms_.empty()) {
    out.kind = project::SelectionKind::None;
    return out;
  }
  if (is_single_region()) {
    out = terms_[0].region;
    if (terms_.size() == 2) out.invert = !out.invert;
    return out;
  }
  out.kind = project::SelectionKind::Strands;
  for (std::size_t s = 0; s < mask.size(); ++s)
    if (mask[s]) out.strands.push_back(int(s));
  return out;
}

}  // namespace coif::tools
