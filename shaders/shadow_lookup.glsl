// Light visibility from the key light's two depth maps (rendered from frame.cam[0], an
// orthographic camera, so depth is linear in cm): the head map gives a hard (PCF-filtered)
// occlusion; the hair map stores the first fibre along each light ray, and the number of fibres
// in front of a point is approximated by (depth - first fibre depth) / fibre spacing, each
// fibre transmitting exp(-absorption) of the light (approximated deep shadow maps, as in
// AMD TressFX).
#ifndef COIF_SHADOW_LOOKUP_GLSL
#define COIF_SHADOW_LOOKUP_GLSL
#include "hair_common.glsl"

layout(set = 0, binding = 7) uniform sampler2D shadow_head;
layout(set = 0, binding = 8) uniform sampler2D shadow_hair;

float key_light_visibility(vec3 p, float extra_bias_cm) {
  if (frame.shadow.w < 0.5) return 1.0;
  vec4 c = frame.cam[0].view_proj * vec4(p, 1.0);
  vec3 ndc = c.xyz / c.w;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
  int size = int(frame.shadow_params.y);
  int r = int(frame.shadow_params.z);
  ivec2 t = clamp(ivec2(uv * float(size)), ivec2(0), ivec2(size - 1));
  float range = frame.shadow.z;
  float head_bias = (frame.shadow_params.x + extra_bias_cm) / range;
  float per_cm = frame.shadow.y / frame.shadow.x;  // absorption per cm of hair
  float sum = 0.0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      ivec2 q = clamp(t + ivec2(dx, dy), ivec2(0), ivec2(size - 1));
      float head_depth = texelFetch(shadow_head, q, 0).r;
      float hair_depth = texelFetch(shadow_hair, q, 0).r;
      float head_vis = ndc.z - head_bias <= head_depth ? 1.0 : 0.0;
      float hair_cm = max(0.0, ndc.z - hair_depth) * range;
      sum += head_vis * exp(-per_cm * hair_cm);
    }
  return sum / float((2 * r + 1) * (2 * r + 1));
}

#endif
