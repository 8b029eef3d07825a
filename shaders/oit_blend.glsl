// The end of both order-independent paths, the linked-list resolve (hair_resolve.comp) and the
// compute rasteriser (hair_raster.comp): the fragments behind the K nearest (the tail) are
// accumulated in any order as an alpha-weighted mean colour with the product of their
// transmittances, in integer fixed point so the sums are exact whatever the order; then the tail
// goes behind the blended K nearest, the opaque head image (background included) behind all, and
// the AOV gets the nearest fragment's projected strand direction and the pixel's coverage.
#ifndef COIF_OIT_BLEND_GLSL
#define COIF_OIT_BLEND_GLSL
#include "hair_common.glsl"

layout(set = 0, binding = COIF_BINDING_HEAD_COLOR) uniform sampler2D head_color;
layout(std430, set = 0, binding = COIF_BINDING_OUT_COLOR) writeonly buffer OutColor { vec4 out_color[]; };
layout(std430, set = 0, binding = COIF_BINDING_OUT_AOV) writeonly buffer OutAov { vec2 out_aov[]; };

const float kTailColorScale = 1024.0;
const float kTailAlphaScale = 4096.0;
const float kTailLogScale = 1024.0;
const uint kTailLogLimit = 40u * 1024u;  // transmittance e^-40: nothing left to add

uint tail_rgb[3];
uint tail_alpha;
uint tail_log;

void clear_tail() {
  tail_rgb[0] = 0u; tail_rgb[1] = 0u; tail_rgb[2] = 0u;
  tail_alpha = 0u;
  tail_log = 0u;
}

void add_tail(vec3 color, float alpha) {
  float a = clamp(alpha, 0.0, 1.0);
  vec3 c = clamp(color, vec3(0.0), vec3(64.0));
  tail_rgb[0] += uint(c.r * a * kTailColorScale + 0.5);
  tail_rgb[1] += uint(c.g * a * kTailColorScale + 0.5);
  tail_rgb[2] += uint(c.b * a * kTailColorScale + 0.5);
  tail_alpha += uint(a * kTailAlphaScale + 0.5);
  // Saturating, not skipping once past the limit: min(total, limit) whatever the order (a sum
  // that stops adding at the limit keeps whichever fragments came first, and the atomics of the
  // compute rasteriser's binning change that order from run to run).
  tail_log = min(tail_log + uint(-log(max(1.0 - a, 1e-4)) * kTailLogScale + 0.5), kTailLogLimit);
}

// `color` and `transmittance`: the K nearest blended front to back; `nearest`: the first point
// of the nearest fragment's segment, or kNoFragment.
const uint kNoFragment = 0xffffffffu;
void write_pixel(ivec2 px, vec3 color, float transmittance, uint nearest) {
  ivec2 size = ivec2(frame.cam[1].viewport.xy);
  uint pixel = uint(px.y * size.x + px.x);
  if (tail_alpha > 0u) {
    float tail_a = 1.0 - exp(-float(tail_log) / kTailLogScale);
    vec3 tail_c = vec3(tail_rgb[0], tail_rgb[1], tail_rgb[2]) / kTailColorScale /
                  (float(tail_alpha) / kTailAlphaScale);
    color += transmittance * tail_a * tail_c;
    transmittance *= 1.0 - tail_a;
  }
  vec4 behind = texelFetch(head_color, px, 0);
  out_color[pixel] = vec4(color + transmittance * behind.rgb, 1.0 - transmittance * (1.0 - behind.a));

  float angle = 0.0;
  if (nearest != kNoFragment) {
    // Direction of the nearest fragment's segment in pixel coordinates (x right, y down rows),
    // folded into [0, pi).
    CameraGPU c = frame.cam[1];
    vec4 a0 = c.view_proj * vec4(points[nearest].xyz, 1.0);
    vec4 a1 = c.view_proj * vec4(points[nearest + 1u].xyz, 1.0);
    vec2 d = (a1.xy / max(a1.w, 1e-6) - a0.xy / max(a0.w, 1e-6)) * c.viewport.xy;
    if (dot(d, d) > 0.0) {
      angle = atan(d.y, d.x);
      if (angle < 0.0) angle += 3.14159265358979;
      if (angle >= 3.14159265358979) angle -= 3.14159265358979;
    }
  }
  out_aov[pixel] = vec2(angle, 1.0 - transmittance);
}

#endif
