#pragma once
// The picture `coif splines` draws so a person can check snapping and lifting by eye: the photo
// (dimmed, grey), the orientation field as a faint hue overlay (hue = angle as in the imaging
// stage's preview, opacity = field_opacity * confidence), and per stroke: the drawn control
// points (hollow grey circles), the snapped control points (filled, coloured by how their depth
// was found: green head, orange override, blue interpolated, red plane), a thin grey line from
// each drawn point to its snapped point, the 2D spline (yellow) and the lifted 3D spline
// projected back into the photo (thin cyan: it departs from the yellow curve only where the
// hair layer's offset along the head normal moved it sideways).
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field.h"
#include "coif/project/document.h"
#include "coif/sketch/sketch.h"

namespace coif::sketch {

struct OverlayOptions {
  double photo_brightness = 0.6;  ///< the photo's grey level scale, [0, 1]
  double field_opacity = 0.35;    ///< hue overlay opacity at confidence 1, [0, 1]
  int point_radius = 4;           ///< control point circles, pixels
  int line_width = 2;             ///< spline line width, pixels
  bool show_lifted = true;        ///< draw the lifted 3D curve's projection
};

/// An RGB image (values in [0, 1]) of the photo's size. `field` may be empty (no hue overlay).
/// BadInput when the photo is empty or the field's size differs from the photo's.
Result<imaging::Image> draw_sketch_overlay(const imaging::Image& photo,
                                           const imaging::OrientationField& field,
                                           const ViewSketch& view,
                                           const OverlayOptions& options = {});

}  // namespace coif::sketch
