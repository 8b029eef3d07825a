#version 450
// Preview pass: shadow_near = the minimum of shadow_keys over each texel's 3x3 neighbourhood
// (see preview_common.glsl).
layout(local_size_x = 8, local_size_y = 8) in;
#include "preview_common.glsl"

void main() {
  ivec2 t = ivec2(gl_GlobalInvocationID.xy);
  int s = int(frame.sizes.z);
  if (t.x >= s || t.y >= s) return;
  uint m = kEmpty;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = clamp(t + ivec2(dx, dy), ivec2(0), ivec2(s - 1));
      m = min(m, shadow_keys[uint(q.y) * uint(s) + uint(q.x)]);
    }
  shadow_near[uint(t.y) * uint(s) + uint(t.x)] = m;
}
