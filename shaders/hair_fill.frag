#version 450
// Fills the per-pixel linked list with shaded, anti-aliased hair fragments. Early depth test
// against the opaque head (depth attachment read-only), no colour output.
#extension GL_GOOGLE_include_directive : require
#include "hair_common.glsl"
#include "ppll.glsl"
#include "hair_shading.glsl"

layout(early_fragment_tests) in;

layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_tangent;
layout(location = 2) noperspective in float v_edge_px;
layout(location = 3) noperspective in float v_half_px;
layout(location = 4) in float v_coverage;
layout(location = 5) in vec3 v_color;
layout(location = 6) flat in uint v_segment;
layout(location = 7) in float v_light;

void main() {
  // Box-filtered edge: the part of this pixel's 1-pixel footprint inside the drawn ribbon.
  float edge = clamp(v_half_px + 0.5 - abs(v_edge_px), 0.0, 1.0);
  float alpha = edge * clamp(v_coverage, 0.0, 1.0) * frame.hair_color.a;
  if (alpha < 1.0 / 1024.0) return;
  // Level of detail: this fragment stands for `density` fibres, whose transmittance multiplies.
  if (frame.model.x != 1.0) alpha = 1.0 - pow(max(1.0 - alpha, 0.0), frame.model.x);
  vec3 color = (frame.counts.w & 1u) != 0u ? v_color  // shaded per point
                                           : shade_hair(v_world, normalize(v_tangent), v_color, v_light);

  uint index = atomicAdd(node_count, 1u);
  if (index >= frame.counts.x) return;  // counted: the host grows the pool and renders again
  uint previous = imageAtomicExchange(heads, ivec2(gl_FragCoord.xy), index);
  nodes[index] = Node(gl_FragCoord.z, v_segment, previous, packHalf2x16(color.rg),
                      packHalf2x16(vec2(color.b, alpha)));
}
