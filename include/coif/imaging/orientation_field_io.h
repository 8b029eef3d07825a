#pragma once
// Orientation fields on disk.
//
// FIELD file: OpenEXR (.exr) or TIFF (.tif, .tiff), 32-bit float, 2 channels named "angle"
// (radians in [0, pi), along the strands, from +x toward +y rows: see orientation_field.h) and
// "confidence" (in [0, 1]), same size as the photo, row 0 at the top.
// PREVIEW file: 8-bit RGB PNG with hue = angle / pi of the colour circle (0 red, pi/6 yellow,
// pi/3 green, pi/2 cyan, 2 pi/3 blue, 5 pi/6 magenta; hue wraps at pi because theta and
// theta + pi are the same orientation) and brightness (HSV value) = confidence.
//
// Writes are atomic: the image goes to a temporary file in the destination folder which is then
// renamed over the destination, so a crash never leaves a half-written field behind.
#include <filesystem>

#include "coif/core/result.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field.h"

namespace coif::imaging {

/// Writes the field as FIELD (.exr or .tif/.tiff, chosen by the extension).
Status write_orientation_field(const OrientationField& field, const std::filesystem::path& path);

/// Reads a FIELD file written by write_orientation_field() (or any 2-channel float EXR/TIFF
/// following the same layout). BadInput when values are outside [0, pi) / [0, 1] or not finite.
Result<OrientationField> read_orientation_field(const std::filesystem::path& path);

/// The preview as an RGB image (values in [0, 1], 3 channels, same size as the field).
Image orientation_preview(const OrientationField& field);

/// Writes orientation_preview() as an 8-bit PNG.
Status write_orientation_preview(const OrientationField& field, const std::filesystem::path& path);

}  // namespace coif::imaging
