#include "coif/fidelity/artist_touches.h"

namespace coif::fidelity {

void add_artist_touches(project::Document& doc, std::string_view groom) {
  if (groom == "ponytail") {
    // The band where the back photo shows the hair gathered, the tail leaving it back and down.
    project::Tie tie;
    tie.center = {0.0, 2.5, -12.3};
    tie.normal = {0.0, -0.6, -1.0};
    tie.radius = 1.4;
    doc.ties.push_back(tie);
  } else if (groom == "shoulder_curly") {
    // Curls from the ears down, clumps in step: waves of the curls' pitch across the hair's
    // layer, sleek on top (the first 8 cm blend in).
    project::StylingStep wave;
    wave.tool = "wave";
    wave.params["period"] = 6.0;
    wave.params["amplitude"] = 1.0;
    wave.params["spread"] = 0.25;
    wave.params["root_blend"] = 8.0;
    doc.styling.push_back(wave);
  }
}

}  // namespace coif::fidelity
