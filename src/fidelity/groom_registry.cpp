// The suite's grooms, their descriptions and their photo looks (hair colour, light, backdrop:
// varied, as real photo sets are).
#include <array>
#include <string>

#include "coif/fidelity/groom.h"
#include "grooms/style.h"

namespace coif::fidelity {

namespace {

using glm::vec3;

const std::array<GroomInfo, 7> kGrooms = {{
    {"chin_bob", "chin-length bob, side part, ends tucked under",
     {vec3(0.030f, 0.020f, 0.014f), vec3(30, 40, 60), 2.0f, vec3(0.55f, 0.65f, 1.0f), 0.4f,
      vec3(0.33f, 0.34f, 0.36f)}, &style::chin_bob},
    {"long_layered", "long layered hair, centre part, gentle waves, over the shoulders",
     {vec3(0.32f, 0.20f, 0.09f), vec3(-30, 45, 55), 2.0f, vec3(0.7f, 0.7f, 0.9f), 0.3f,
      vec3(0.20f, 0.24f, 0.28f)}, &style::long_layered},
    {"ponytail", "ponytail tied at the back of the head, falling down the back",
     {vec3(0.22f, 0.055f, 0.020f), vec3(45, 35, 40), 2.3f, vec3(0.5f, 0.6f, 0.9f), 0.35f,
      vec3(0.36f, 0.35f, 0.32f)}, &style::ponytail},
    {"shoulder_curly", "shoulder-length spiral curls, full below the ears",
     {vec3(0.055f, 0.030f, 0.018f), vec3(20, 50, 55), 2.5f, vec3(0.6f, 0.6f, 0.8f), 0.4f,
      vec3(0.40f, 0.38f, 0.35f)}, &style::shoulder_curly},
    {"short_crop", "short crop, longer on top and brushed forward, tapered sides",
     {vec3(0.26f, 0.17f, 0.08f), vec3(-20, 50, 50), 2.2f, vec3(0.55f, 0.65f, 1.0f), 0.35f,
      vec3(0.26f, 0.28f, 0.30f)}, &style::short_crop},
    {"side_swept", "side-swept bang over the forehead, deep side part, past the shoulders",
     {vec3(0.12f, 0.065f, 0.032f), vec3(40, 45, 45), 2.2f, vec3(0.55f, 0.6f, 0.9f), 0.35f,
      vec3(0.30f, 0.30f, 0.34f)}, &style::side_swept},
    {"bun", "bun high at the back of the head, hair combed tight over the scalp",
     {vec3(0.018f, 0.014f, 0.012f), vec3(25, 55, 45), 2.2f, vec3(0.6f, 0.65f, 0.9f), 0.45f,
      vec3(0.38f, 0.36f, 0.37f)}, &style::bun},
}};

}  // namespace

std::span<const GroomInfo> grooms() { return kGrooms; }

Result<const GroomInfo*> find_groom(std::string_view name) {
  std::string names;
  for (const GroomInfo& g : kGrooms) {
    if (g.name == name) return &g;
    names += (names.empty() ? "" : ", ") + std::string(g.name);
  }
  return not_found("no groom named '" + std::string(name) + "' in the fidelity suite; the grooms are: " +
                   names);
}

Result<Strands> generate_groom(const GroomInfo& groom, const head::HeadModel& head,
                               const GroomOptions& options) {
  if (options.strands < 100 || options.strands > 200000)
    return bad_input("fidelity groom " + std::string(groom.name) + ": strands " +
                     std::to_string(options.strands) + " is outside 100..200000");
  return groom.generate(head, options);
}

}  // namespace coif::fidelity
