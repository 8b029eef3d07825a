// The key light's deep opacity map (Yuksel and Keyser, "Deep Opacity Maps", 2008), written by
// hair_opacity.comp and read by shadow_lookup.glsl. Every texel stores the depth of the first
// fibre along its light ray and, for COIF_OPACITY_LAYERS depth intervals behind it (0, 0.04,
// 0.08, 0.16, ... 2.56 cm and beyond, doubling: thin near the lit surface where the light still
// is, wide deep inside where little is left), the fibres found there: their summed coverage
// (fibre widths per texel width, so one layer of fibres lying side by side counts 1), the mean
// and the spread of their depths. The fibres in front of a point are then each interval's count
// times the part of its spread in front of the point, so a thin layer counts whole as soon as the
// point is behind it, wherever the layers lie: the light falls as exp(-absorption * fibres)
// through real fibres, not through an assumed fibre spacing.
// Texel layout, 16 uints: [0] first depth (cm from the light's near plane; +inf: no hair),
// [1 + k] packHalf2x16(count_k, mean_k - first), [9 + k/2] packHalf2x16(spread of 2k, 2k + 1).
#ifndef COIF_OPACITY_MAP_GLSL
#define COIF_OPACITY_MAP_GLSL
#include "coif/render/hair_bindings.h"

const uint kOpacityStride = 16u;

#ifdef COIF_OPACITY_WRITER
layout(std430, set = 0, binding = COIF_BINDING_OPACITY) writeonly buffer Opacity { uint opacity[]; };
#else
layout(std430, set = 0, binding = COIF_BINDING_OPACITY) readonly buffer Opacity { uint opacity[]; };

// Fibres (in coverage units) between the light and a point `depth_cm` deep along texel `texel`'s
// ray; `bias_cm` keeps a fibre from shadowing itself.
float fibres_in_front(uint texel, float depth_cm, float bias_cm) {
  uint base = texel * kOpacityStride;
  float d = depth_cm - uintBitsToFloat(opacity[base]) - bias_cm;
  if (!(d > 0.0)) return 0.0;  // in front of the first fibre, or no hair on this ray
  float n = 0.0;
  for (uint k = 0u; k < uint(COIF_OPACITY_LAYERS); ++k) {
    vec2 count_mean = unpackHalf2x16(opacity[base + 1u + k]);
    if (count_mean.x <= 0.0) continue;
    vec2 spreads = unpackHalf2x16(opacity[base + 1u + uint(COIF_OPACITY_LAYERS) + k / 2u]);
    float s = (k & 1u) == 0u ? spreads.x : spreads.y;
    n += count_mean.x * clamp((d - count_mean.y + s) / max(2.0 * s, 1e-4), 0.0, 1.0);
  }
  return n;
}
#endif

// Interval of a fibre `d` cm behind the first: [0, 0.04), [0.04, 0.08), [0.08, 0.16), ...
uint opacity_layer(float d) {
  if (d < 0.04) return 0u;
  return min(uint(floor(log2(d / 0.04))) + 1u, uint(COIF_OPACITY_LAYERS) - 1u);
}

// Where interval `l` starts and how wide it is (the last one runs on past its width).
float opacity_layer_start(uint l) { return l == 0u ? 0.0 : 0.04 * exp2(float(l) - 1.0); }
float opacity_layer_width(uint l) { return l == 0u ? 0.04 : 0.04 * exp2(float(l) - 1.0); }

#ifdef COIF_OPACITY_WRITER
// acc += a * b in 64-bit fixed point (acc.x the low word, acc.y the high word).
void add_fixed(inout uvec2 acc, uint a, uint b) {
  uint hi, lo, carry;
  umulExtended(a, b, hi, lo);
  acc.x = uaddCarry(acc.x, lo, carry);
  acc.y += hi + carry;
}
float fixed_to_float(uvec2 acc) { return float(acc.y) * 4294967296.0 + float(acc.x); }
#endif

#endif
