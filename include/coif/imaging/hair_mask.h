#pragma once
// The hair region of a reference photo (its "hair mask"): where the photo shows hair. One module
// for every user: `coif score` compares the rendered silhouette with it, and the volume stage
// carves the visual hull from it (volume/photo_hull.h).
//
// Three ways to get it, cheapest first:
//   alpha_hair_mask      a photo with a non-trivial alpha channel (some pixel below 1) is a hair
//                        matte: hair is alpha >= 0.5, exactly, at the photo's pixels.
//   texture_hair_region  hair is where the photo has an oriented fine texture: the field's
//                        confidence >= confidence AND the local RMS of the luminance's high-pass
//                        (luminance minus a Gaussian blur of texture_sigma px, RMS over a Gaussian
//                        of energy_sigma px) >= texture. Confidence alone is not enough: the
//                        structure tensor is contrast-invariant, so smoothly shaded skin and
//                        silhouette edges are "confident" too; the texture energy rejects them
//                        (strands make many fine parallel edges, skin none). The mask is then
//                        closed (fills the gaps between strands) and opened (drops thin edge
//                        lines and specks) with discs of close_radius / open_radius px, and parts
//                        much smaller than the largest are dropped.
//   segment_hair         OpenCV grabCut (iterated graph cuts over colour GMMs) on the photo
//                        reduced to at most max_size (256) px on its long side, seeded thus:
//                        the artist's strokes are sure hair; the texture region and the part of
//                        the head's silhouette that is scalp are probable hair; the visible face
//                        is probable background even where it is textured (a veil of strands
//                        over it is not the hair's outline: bangs come from strokes), the neck
//                        and shoulders probable background unless textured; everything else
//                        probable background; the image border sure background except where
//                        hair leaves the frame (a seed touches it). The result is upsampled.
// Brush edits (apply_mask_brush) are replayed over any of them, in photo pixels.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "coif/core/result.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field.h"

namespace coif::imaging {

/// A binary mask: pixels[y * width + x] is 1 for hair, 0 elsewhere; row-major like Image.
struct HairMask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
  bool empty() const { return width <= 0 || height <= 0; }
  std::int64_t count() const;  ///< hair pixels
  /// count() / (width * height), 0 for an empty mask.
  double coverage() const;
};

/// True when the photo has an alpha channel that says something (some alpha below 0.999): an
/// all-opaque alpha (renders over a backdrop, most camera files) carries no region.
bool has_informative_alpha(const Image& photo);

/// alpha >= 0.5 at every pixel; BadInput when the photo has no alpha channel.
Result<HairMask> alpha_hair_mask(const Image& photo);

struct TextureRegionParams {
  float confidence = 0.3f;     ///< orientation confidence for "oriented", [0, 1]
  float texture = 0.006f;      ///< high-pass RMS (gray levels in [0, 1]) for "hair texture"
  float texture_sigma = 1.5f;  ///< px, the blur the high-pass subtracts
  /// px, the window of the RMS: small, so that one strong edge (a shoulder against the
  /// backdrop) makes a band thin enough for the open to remove.
  float energy_sigma = 2.0f;
  int close_radius = 4;        ///< px, morphological close (0: none)
  int open_radius = 7;         ///< px, morphological open after it (0: none)
  /// Connected parts smaller than this fraction of the largest are dropped.
  float min_part_fraction = 0.05f;
};

/// The texture-and-confidence estimate above. `field` is the photo's orientation field (same
/// size); BadInput when the sizes differ.
Result<HairMask> texture_hair_region(const Image& photo, const OrientationField& field,
                                     const TextureRegionParams& params = {});

/// What a triangle of the head says about the hair over it.
enum class HeadPart : std::uint8_t {
  Scalp,  ///< probable hair
  Face,   ///< probable background, even where it has texture: hair over the face comes from
          ///< strokes (sure hair) or the brush, never from a veil's texture
  Body,   ///< neck, shoulders, chest: probable background unless textured (hair lies there)
};

/// The head projected into the photo (photo pixels), for seeding: its triangles with the depth
/// of each vertex toward the camera (larger = nearer) and each triangle's part.
struct HeadSilhouette {
  std::vector<glm::dvec2> points;        ///< #V photo pixels
  std::vector<double> depth;             ///< #V, cm toward the camera
  std::vector<glm::ivec3> triangles;     ///< #T vertex indices
  std::vector<HeadPart> part;            ///< #T
};

struct SegmentSeeds {
  /// Polylines in photo pixels that run along hair (the view's strokes): sure hair.
  std::vector<std::vector<glm::dvec2>> strokes;
  /// Optional: the head in the photo. Its visible scalp is probable hair, the rest probable
  /// background.
  const HeadSilhouette* head = nullptr;
};

struct SegmentParams {
  /// px, long side of the photo as segmented. grabCut's cost grows faster than its pixels
  /// (coif_bench_hull: ~0.07 s at 160 px, ~0.25 s at 256, ~1 s at 512 with 2 iterations on
  /// one core); 256 px of a 48 cm photo are 0.19 cm each, finer than the 1 cm cells carved.
  int max_size = 384;
  int iterations = 3;          ///< grabCut iterations
  float stroke_width = 2.0f;   ///< px at the segmented size, sure-hair band along each stroke
  int border = 2;              ///< px at the segmented size, sure-background frame
  /// The texture region as computed at the segmented size (radii in those pixels: smaller
  /// than `coif score`'s, whose photos are 2-4 times larger).
  TextureRegionParams texture{0.3f, 0.006f, 1.0f, 1.5f, 2, 3, 0.05f};
  /// Orientation field parameters at the segmented size (for the confidence seed).
  OrientationParams orientation{5, 5, 1.0f, GradientFilter::DerivativeOfGaussian, {1.0f, 2.0f}};
  /// Over the head's skin (its projected face, neck and body; not the scalp) grabCut's hair is
  /// kept only within this many px (segmented size) of the texture region or a stroke: hair
  /// lying over skin shows its strands, and lit skin of a colour near the hair's (red hair,
  /// fair skin) is otherwise taken for hair. Negative: no such rule.
  int skin_texture_reach = 3;
  /// Morphological close of grabCut's result (strand gaps), px at the segmented size.
  int close_radius = 2;
  float min_part_fraction = 0.05f;  ///< as TextureRegionParams::min_part_fraction
};

/// grabCut segmentation as described above, returned at the photo's size. BadInput for an empty
/// photo; Internal when grabCut itself fails (no seeds of one kind, an OpenCV exception), with
/// OpenCV's reason.
Result<HairMask> segment_hair(const Image& photo, const SegmentSeeds& seeds,
                              const SegmentParams& params = {});

/// One brush stroke over a mask: a disc of `radius` px swept along the polyline `points`
/// (photo pixels, one point = one dab), painting hair (add) or erasing it.
struct MaskBrush {
  bool add = true;
  double radius = 10.0;
  std::vector<glm::dvec2> points;
};
/// Replays the strokes in order (later strokes win).
void apply_mask_brush(HairMask& mask, std::span<const MaskBrush> strokes);

/// A mask that cannot be trusted to carve: empty, or covering nearly the whole photo (more than
/// `max_coverage`), which is what a failed segmentation or a photo without a backdrop gives.
/// Returns the reason ("the hair mask is empty", "the hair mask covers 99% of the photo"), or
/// an empty string when the mask is usable.
std::string mask_problem(const HairMask& mask, double max_coverage = 0.97);

/// For carving: the distance from each pixel of a reduced grid to the nearest hair pixel.
/// The mask is reduced to at most max_size px on its long side (a reduced pixel is hair when
/// any photo pixel under it is, so the hull never loses hair), then distance-transformed.
struct MaskDistance {
  int width = 0;
  int height = 0;
  double scale = 1.0;              ///< photo pixels per map pixel (>= 1)
  std::vector<float> distance_px;  ///< width * height, map pixels; 0 on hair
};
MaskDistance mask_distance(const HairMask& mask, int max_size = 512);

/// The mask as an image (1 channel, 0 or 1), for previews and `coif build --masks`.
Image mask_image(const HairMask& mask);

}  // namespace coif::imaging
