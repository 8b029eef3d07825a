#pragma once
// Ground-truth grooms of the fidelity suite (issue #12 item 1): hairstyles written by code as
// explicit strand curves on the canonical head, NOT grown by Coif's pipeline or its templates,
// so the suite measures how well Coif recovers hair it did not make. One file per groom under
// src/fidelity/grooms/; this registry lists them by name.
//
// Each groom roots its strands on the canonical scalp (growth::sample_follicles, jittered, by
// area), integrates them with the drape machinery (fidelity/drape.h: comb on the scalp, gravity,
// sliding over the body, the face kept clear) and adds the style's own variation: per-strand
// length jitter, clumps that share a guide, waves or curls where the style has them. Same
// options, same strands, bit for bit (every random draw comes from a stream of the seed and the
// strand index).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/growth/strands.h"
#include "coif/head/head_model.h"

namespace coif::fidelity {

struct GroomOptions {
  int strands = 12000;      ///< follicles (strands), 100..200000
  std::uint64_t seed = 1;   ///< every random draw of the groom
};

/// How the groom's photos are lit and coloured (varied per groom, as real photos are).
struct GroomLook {
  glm::vec3 hair_color{0.11f, 0.055f, 0.028f};  ///< linear RGB
  glm::vec3 key_light{25.0f, 45.0f, 55.0f};     ///< position, cm (front view; mirrored per view)
  float key_intensity = 2.2f;
  glm::vec3 fill_color{0.55f, 0.65f, 1.0f};
  float fill_intensity = 0.35f;
  glm::vec3 background{0.30f, 0.31f, 0.33f};    ///< linear RGB of the backdrop
};

struct GroomInfo {
  std::string_view name;         ///< registry name, e.g. "chin_bob" (also the folder name)
  std::string_view description;  ///< one line for docs/fidelity.md
  GroomLook look;
  /// Builds the strands on `head` (the canonical head). BadInput for options out of range.
  Result<Strands> (*generate)(const head::HeadModel& head, const GroomOptions& options);
};

/// Every groom, in the suite's order.
std::span<const GroomInfo> grooms();
/// The groom named `name`, or NotFound listing the names.
Result<const GroomInfo*> find_groom(std::string_view name);
/// generate() with the options checked.
Result<Strands> generate_groom(const GroomInfo& groom, const head::HeadModel& head,
                               const GroomOptions& options);

}  // namespace coif::fidelity
