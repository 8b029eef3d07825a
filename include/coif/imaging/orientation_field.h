#pragma once
// The 2D orientation field of a hair photo (paper section 3, after Kass and Witkin 1987): the
// structure tensor of the image gradients, J = sum over an M x N window of [gx gx, gx gy; gx gy, gy gy],
// whose dominant eigenvector is the local gradient direction; hair strands run perpendicular to it.
//
// Angle convention (every consumer relies on it): an angle theta in [0, pi) radians is measured
// from the image's +x axis (columns, rightwards) toward its +y axis (rows, DOWNWARDS), i.e.
// clockwise on screen. Strands going down-right at 30 degrees below the horizontal have
// theta = pi/6. The direction (cos theta, sin theta) is an orientation, not a vector: a strand is
// equally well described by -(cos theta, sin theta); see direction() and align_with().
//
// Confidence in [0, 1] is the coherence (l1 - l2) / (l1 + l2) of the tensor's eigenvalues
// l1 >= l2 >= 0: 1 where every gradient in the window is parallel (a clean strand pattern),
// 0 where they are isotropic (flat skin, noise, crossings). It is contrast-invariant, so a dim
// but regular strand pattern is as confident as a bright one; windows whose gradient energy is
// below OrientationParams::energy_floor (perfectly flat areas) get confidence 0.
#include <vector>

#include <glm/vec2.hpp>

#include "coif/core/result.h"
#include "coif/imaging/image.h"

namespace coif::imaging {

enum class GradientFilter {
  DerivativeOfGaussian,  ///< exact derivative of a Gaussian of gradient_sigma (default)
  Scharr,                ///< 3x3 Scharr after a Gaussian pre-blur of gradient_sigma (if > 0)
};

struct OrientationParams {
  /// Structure-tensor window, pixels: window_x columns by window_y rows (the paper's M x N).
  /// Each must be odd and >= 1 (a box filter centred on the pixel).
  int window_x = 7;
  int window_y = 7;
  /// Scale of the gradient filter, pixels (> 0 for DerivativeOfGaussian).
  float gradient_sigma = 1.0f;
  GradientFilter gradient_filter = GradientFilter::DerivativeOfGaussian;
  /// Multi-scale: each entry s > 0 multiplies the window (rounded to the nearest odd size); per
  /// pixel the scale with the highest confidence wins. {1} is the single-scale field. Gradients
  /// are computed once, so extra scales cost only a box filter and the eigen-analysis each.
  std::vector<float> scales = {1.0f};
  /// Tensor trace (l1 + l2, in squared gray levels per pixel^2 with gray in [0, 1], averaged over
  /// the window) below which the orientation is undefined and confidence is 0.
  float energy_floor = 1e-8f;
};

/// Checks the parameters; the message names the offending field and the fix.
Status validate(const OrientationParams& params);

/// A per-pixel orientation field, the same size as the image it came from.
///   angle[y * width + x]       radians in [0, pi), along the strands (convention above)
///   confidence[y * width + x]  in [0, 1]
struct OrientationField {
  int width = 0;
  int height = 0;
  std::vector<float> angle;
  std::vector<float> confidence;

  bool empty() const { return width <= 0 || height <= 0; }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

/// The structure-tensor field of an image (colour images are reduced with luminance() first).
/// BadInput for an empty image or invalid params.
Result<OrientationField> compute_orientation_field(const Image& image,
                                                   const OrientationParams& params = {});

/// Reference photos are analysed at most this many pixels on their long side. The structure
/// tensor's window and scales, and stroke snapping's steps and reach, are in pixels of the photo
/// at that size, so a sharper photo of the same hair (a 4000 px scan rather than a 1000 px one)
/// gives the same field and snaps the same strokes the same distance in centimetres.
inline constexpr int kAnalysisSize = 1024;

/// Photo pixels per analysis pixel: 1 up to kAnalysisSize on the long side, beyond it the long
/// side over kAnalysisSize.
double analysis_scale(int width, int height);

/// The photo reduced to its analysis size (area averaging); the photo itself when it is no
/// larger than kAnalysisSize.
Image reduce_to_analysis_size(const Image& photo);

/// The field of a reference photo: computed on the photo reduced to its analysis size (area
/// averaging) when it is larger, then resampled to the photo's own pixels with sample(), so
/// callers index it like the photo. Equal to compute_orientation_field() up to kAnalysisSize.
Result<OrientationField> compute_photo_orientation_field(const Image& photo,
                                                         const OrientationParams& params = {});

/// The field resampled to width x height pixels with sample() (doubled-angle bilinear): the
/// pixel centres of the new grid map onto the old one by the ratio of the sizes.
OrientationField resample_orientation_field(const OrientationField& field, int width, int height);

/// The paper's strawman, for comparisons only: the direction of one 3x3 Sobel gradient per
/// pixel rotated by 90 degrees, with no tensor smoothing. Confidence is 1 where the gradient is
/// non-zero, else 0.
OrientationField compute_sobel_orientation(const Image& image);

/// The strand direction for an angle: (cos theta, sin theta) in image coordinates (+x right,
/// +y down). Its sign is arbitrary: the field cannot tell root from tip.
glm::vec2 direction(float angle);

/// Flips d (a direction from the field) to point within 90 degrees of reference, so a spline
/// traced through the field keeps going the same way. Returns d unchanged if reference is zero.
glm::vec2 align_with(glm::vec2 d, glm::vec2 reference);

/// Wraps any angle into [0, pi).
float wrap_angle(float angle);

/// Unsigned difference of two orientations modulo pi, in [0, pi/2].
float angle_difference(float a, float b);

struct OrientationSample {
  float angle = 0;       ///< radians in [0, pi)
  float confidence = 0;  ///< in [0, 1]
};

/// The field at a subpixel point p (continuous image coordinates: pixel (x, y) has its centre
/// at (x + 0.5, y + 0.5); points outside are clamped to the border). Bilinear over the four
/// nearest pixel centres in the doubled-angle space, where theta and theta + pi coincide: the
/// vectors c_i (cos 2 theta_i, sin 2 theta_i) are averaged with bilinear weights; the angle is
/// half the average's argument and the confidence its length. So four confident pixels that
/// agree give their confidence, and pixels that disagree cancel toward 0.
OrientationSample sample(const OrientationField& field, glm::vec2 p);

/// direction(sample(field, p).angle): unit vector, sign arbitrary (see align_with()).
glm::vec2 sample_direction(const OrientationField& field, glm::vec2 p);

}  // namespace coif::imaging
