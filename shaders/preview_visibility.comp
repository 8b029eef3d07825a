#version 450
// Preview pass, once per scene and key light: the key light's visibility of every hair point
// and head vertex. The light depth below the first hair or head from the light (the nearest
// within a texel, shadow_near) times an optical depth per unit of it, bilinear over the 2x2
// texels around the point.
layout(local_size_x = 64) in;
#include "preview_common.glsl"

float key_visibility(vec3 p) {
  if (frame.shadow.z < 0.5) return 1.0;
  Projected l = project(0u, p);
  vec2 f = l.px - 0.5;
  ivec2 base = ivec2(floor(f));
  vec2 w = f - vec2(base);
  int hi = int(frame.sizes.z) - 1;
  float vis = 0.0;
  for (int dy = 0; dy <= 1; ++dy)
    for (int dx = 0; dx <= 1; ++dx) {
      ivec2 t = clamp(base + ivec2(dx, dy), ivec2(0), ivec2(hi));
      uint k = shadow_near[uint(t.y) * frame.sizes.z + uint(t.x)];
      float below = k == kEmpty ? 0.0 : max(0.0, l.depth - uintBitsToFloat(k) - frame.shadow.y);
      float tap = exp(-below * frame.shadow.x);
      vis += tap * (dx == 0 ? 1.0 - w.x : w.x) * (dy == 0 ? 1.0 - w.y : w.y);
    }
  return vis;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  uint n_points = frame.counts.x;
  if (i >= n_points + frame.counts.y) return;
  vec3 p = i < n_points ? points[i].xyz : head_vertices[2u * (i - n_points)].xyz;
  visibility[i] = key_visibility(p);
}
