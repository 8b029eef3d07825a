#pragma once
// Synthetic hair photos with known orientation at every strand pixel, for accuracy tests,
// benchmarks and demos of the orientation field.
//
// Strands are the level curves psi = const of a stream function psi(x, y), so they never cross
// and the true strand direction at any point is perpendicular to grad psi (known analytically):
//   Straight: psi = q                                  (q: distance across the main direction)
//   Wavy:     psi = q - A sin(2 pi s / wave_length)     (s: distance along it)
//   Curly:    psi = (L / pi) sin(pi s / L) sin(pi q / L), closed ringlets in cells of L x L pixels
// Strand k sits at psi = (k + jitter_k) * strand_spacing, with its own width and brightness drawn
// from the seed; it is drawn anti-aliased (exact box-filter coverage of the pixel across the
// strand), then the image is blurred, gets Gaussian noise and goes through OpenImageIO's JPEG
// writer and Coif's own loader. Everything derives from the seed: the same parameters give the
// same image bit for bit on one machine.
#include <cstdint>
#include <string_view>
#include <vector>

#include "coif/core/result.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field.h"

namespace coif::imaging {

enum class HairFlow { Straight, Wavy, Curly };
std::string_view to_string(HairFlow flow);

struct SyntheticHairParams {
  int width = 512;   ///< pixels
  int height = 512;  ///< pixels
  HairFlow flow = HairFlow::Straight;
  std::uint64_t seed = 1;
  /// Main strand direction, radians (convention of orientation_field.h: from +x toward +y rows).
  /// Curly: the rotation of the grid of ringlet cells.
  float angle = 1.1f;
  float strand_spacing = 4.0f;     ///< mean distance between neighbouring strands, pixels
  float min_strand_width = 1.0f;   ///< pixels
  float max_strand_width = 2.5f;   ///< pixels
  float wave_length = 120.0f;      ///< Wavy: pixels along the strands per period
  float wave_amplitude = 14.0f;    ///< Wavy: pixels of sideways swing
  float curl_cell = 100.0f;        ///< Curly: side of one ringlet cell, pixels
  float background = 0.12f;        ///< brightness between strands, [0, 1]
  float min_brightness = 0.35f;    ///< strand brightness range, [0, 1]
  float max_brightness = 0.95f;
  float blur_sigma = 0.7f;         ///< Gaussian blur, pixels (0: none)
  float noise_sigma = 0.02f;       ///< additive Gaussian noise per channel (0: none)
  int jpeg_quality = 85;           ///< JPEG round trip at this quality, 1-100 (0: none)
  /// Ground truth is withheld (mask 0) where the flow curls tighter than this radius, pixels,
  /// or where |grad psi| < min_flow_speed * its maximum (ringlet centres, saddles between
  /// ringlets): there the strand direction changes within a pixel and no windowed estimate
  /// (nor a human) can name one direction.
  float min_curvature_radius = 8.0f;
  float min_flow_speed = 0.2f;
};

struct SyntheticHair {
  Image image;  ///< RGB, values in [0, 1], ColorEncoding::AsStored
  /// True strand angle at every pixel centre, radians in [0, pi), width * height, row-major.
  std::vector<float> true_angle;
  /// 1 where a strand covers at least half of the pixel and the orientation is well defined
  /// (see min_curvature_radius), else 0; width * height, row-major.
  std::vector<std::uint8_t> strand_mask;
};

/// BadInput for sizes outside [16, 8192] or inconsistent parameters; Io if the JPEG round trip
/// cannot use the temporary folder.
Result<SyntheticHair> generate_synthetic_hair(const SyntheticHairParams& params);

struct AngularError {
  double mean_deg = 0;    ///< mean |angle - truth| modulo 180 degrees, in [0, 90]
  double median_deg = 0;
  double p90_deg = 0;     ///< 90th percentile
  std::size_t pixels = 0; ///< pixels compared
};

/// Error of a field against the truth over the pixels where mask is 1, skipping a border of
/// `border` pixels (where any windowed estimator sees past the image edge).
AngularError angular_error(const OrientationField& field, const std::vector<float>& true_angle,
                           const std::vector<std::uint8_t>& mask, int border = 0);

}  // namespace coif::imaging
