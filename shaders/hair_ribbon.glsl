// Body of hair.vert (the linked-list path's view pass). Camera-facing ribbons expanded from the
// strand points (vertex pulling, no line primitives):
// vertex 2p and 2p+1 are the two sides of point p; the index buffer joins consecutive points
// of a strand into two triangles. The ribbon is at least lens.w pixels wide (plus half a pixel
// of margin each side for the edge falloff); the fragment shader turns real/drawn width into
// coverage, as AMD TressFX does.
// The view pass also looks up the key light's visibility here, once per strand point instead of
// once per fragment (5x fewer lookups at typical densities; shadows vary slowly along a fibre).
#include "hair_common.glsl"
#include "shadow_lookup.glsl"
#include "hair_shading.glsl"

layout(push_constant) uniform Push { uint camera; } pc;

layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_tangent;
layout(location = 2) noperspective out float v_edge_px;  // signed distance from the centre line
layout(location = 3) noperspective out float v_half_px;  // half the drawn width (no margin)
layout(location = 4) out float v_coverage;               // real width / drawn width, <= 1
layout(location = 5) out vec3 v_color;
layout(location = 6) flat out uint v_segment;
layout(location = 7) out float v_light;  // key light visibility in [0, 1]

void main() {
  uint p = uint(gl_VertexIndex) >> 1;
  float side = (gl_VertexIndex & 1) == 0 ? -1.0 : 1.0;
  vec4 P = points[p];
  vec3 T = point_tangent(p);

  CameraGPU c = frame.cam[pc.camera];
  vec4 clip = c.view_proj * vec4(P.xyz, 1.0);
  // Screen-space tangent: the derivative of clip.xy / clip.w along T (exact, no finite step
  // that could cross the eye plane), scaled to pixels.
  vec4 dclip = c.view_proj * vec4(T, 0.0);
  vec2 sdir = (dclip.xy * clip.w - clip.xy * dclip.w) * (0.5 * c.viewport.xy);
  float len = length(sdir);
  vec2 n = len > 1e-12 ? vec2(-sdir.y, sdir.x) / len : vec2(1.0, 0.0);

  float w = max(clip.w, 1e-6);
  float px_per_cm = 0.5 * c.viewport.y * c.lens.z / w;
  float real_px = 2.0 * P.w * px_per_cm;
  float drawn_px = max(real_px, c.lens.w);
  float half_extent = 0.5 * drawn_px + 0.5;
  clip.xy += n * (side * half_extent) * 2.0 * c.viewport.zw * clip.w;
  gl_Position = clip;

  v_world = P.xyz;
  v_tangent = T;
  v_edge_px = side * half_extent;
  v_half_px = 0.5 * drawn_px;
  v_coverage = drawn_px > 0.0 ? real_px / drawn_px : 0.0;
  v_color = fibre_base_color(p);
  v_segment = p;
  v_light = key_light_visibility(P.xyz, 0.0);
  // Per-point shading (level of detail): the shading of a fibre depends only on its position
  // and tangent, which vary slowly along it, so the fragments interpolate it.
  if ((frame.counts.w & 1u) != 0u) v_color = shade_hair(P.xyz, T, v_color, v_light);
}
