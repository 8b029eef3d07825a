// Light visibility from the key light (frame.cam[0], an orthographic camera, so depth is linear
// in cm): the head's depth map gives a hard (PCF-filtered) occlusion; the hair's deep opacity
// map (opacity_map.glsl) counts the fibres really between the point and the light, each
// transmitting exp(-absorption) of it, filtered over the same (2r+1)^2 footprint.
#ifndef COIF_SHADOW_LOOKUP_GLSL
#define COIF_SHADOW_LOOKUP_GLSL
#include "hair_common.glsl"
#include "opacity_map.glsl"

layout(set = 0, binding = COIF_BINDING_SHADOW_HEAD) uniform sampler2D shadow_head;

float key_light_visibility(vec3 p, float extra_bias_cm) {
  if (frame.shadow.w < 0.5) return 1.0;
  vec4 c = frame.cam[0].view_proj * vec4(p, 1.0);
  vec3 ndc = c.xyz / c.w;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
  int r = int(frame.shadow_params.z);
  float range = frame.shadow.z;
  float taps = float((2 * r + 1) * (2 * r + 1));

  int size = int(frame.shadow_params.y);
  ivec2 t = clamp(ivec2(uv * float(size)), ivec2(0), ivec2(size - 1));
  float head_bias = (frame.shadow_params.x + extra_bias_cm) / range;
  float head = 0.0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      ivec2 q = clamp(t + ivec2(dx, dy), ivec2(0), ivec2(size - 1));
      head += ndc.z - head_bias <= texelFetch(shadow_head, q, 0).r ? 1.0 : 0.0;
    }

  int osize = int(frame.shadow_params.w);
  ivec2 o = clamp(ivec2(uv * float(osize)), ivec2(0), ivec2(osize - 1));
  float depth_cm = ndc.z * range;
  float hair = 0.0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      ivec2 q = clamp(o + ivec2(dx, dy), ivec2(0), ivec2(osize - 1));
      hair += exp(-frame.shadow.y * fibres_in_front(uint(q.y * osize + q.x), depth_cm, frame.shadow.x));
    }
  return (head / taps) * (hair / taps);
}

#endif
