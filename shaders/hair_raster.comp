#version 450
// Compute rasteriser, pass 4 for the view: one workgroup per screen tile, one invocation per
// pixel. Every fragment of the tile's segments (tile_batch.glsl) in front of the head is kept in
// a K-buffer of the K nearest, ordered by depth and then segment id (a total order: the image
// does not depend on the order of the tile's list), or accumulated in the order-independent tail
// (oit_blend.glsl) with the colour interpolated from the points' shading. The K nearest are then
// shaded per fragment (position, tangent and light visibility interpolated along the segment, as
// the linked-list path's fragment shader does), or interpolated when shading is per point, and
// blended front to back over the tail and the head.
#extension GL_GOOGLE_include_directive : require
#define COIF_TILE_BATCH_COLORS
#include "tile_batch.glsl"
#include "oit_blend.glsl"
#include "hair_shading.glsl"

layout(local_size_x = COIF_TILE_SIZE, local_size_y = COIF_TILE_SIZE) in;
layout(constant_id = 0) const uint K = 8;
layout(set = 0, binding = COIF_BINDING_HEAD_DEPTH) uniform sampler2D head_depth;

// The K nearest, nearest first; an empty slot holds depth kEmpty, after every fragment (window
// depths are in [0, 1], their bits at most 0x3f800000). Indexed only by constants after the
// loops over K unroll, so they stay in registers (on lavapipe a dynamically indexed array is
// memory, gathered lane by lane).
const uint kEmpty = 0xffffffffu;
uint best_depth[K];  // floatBitsToUint of the window depth (>= 0, so the bits order as the floats)
uint best_id[K];     // the segment's first point
uint best_ta[K];     // packHalf2x16(t along the segment, alpha)

bool before(uint da, uint ia, uint db, uint ib) { return da < db || (da == db && ia < ib); }

vec3 segment_color(uint q, float t) {
  return mix(point_shaded(q), point_shaded(q + 1u), t);
}

// Fragment (q, t) shaded as the linked-list path's fragment shader shades it.
vec3 shade_fragment(uint q, float t) {
  if ((frame.counts.w & 1u) != 0u) return segment_color(q, t);
  uvec4 a = point_shade[q], b = point_shade[q + 1u];
  vec4 ta = vec4(unpackHalf2x16(a.x), unpackHalf2x16(a.y));
  vec4 tb = vec4(unpackHalf2x16(b.x), unpackHalf2x16(b.y));
  vec4 tv = mix(ta, tb, t);
  vec3 T = dot(tv.xyz, tv.xyz) > 1e-12 ? normalize(tv.xyz) : vec3(0.0, -1.0, 0.0);
  vec3 P = mix(points[q].xyz, points[q + 1u].xyz, t);
  vec3 base = mix(fibre_base_color(q), fibre_base_color(q + 1u), t);
  return shade_hair(P, T, base, tv.w);
}

void main() {
  uvec2 tile = gl_WorkGroupID.xy;
  uint ti = tile.y * pc.v.y + tile.x;
  ivec2 px = ivec2(tile * uint(COIF_TILE_SIZE) + gl_LocalInvocationID.xy);
  ivec2 size = ivec2(frame.cam[1].viewport.xy);
  bool inside = px.x < size.x && px.y < size.y;
  vec2 p = vec2(px) + 0.5;
  float head_z = inside ? texelFetch(head_depth, px, 0).r : 0.0;
  float opacity = frame.hair_color.a;
  float density = frame.model.x;

  clear_tail();
  for (uint j = 0u; j < K; ++j) {
    best_depth[j] = kEmpty;
    best_id[j] = 0u;
    best_ta[j] = 0u;
  }
  // Pixels past the image's edge take part in the batches' loads but are hit by nothing (the
  // loops stay uniform: no per-invocation exit).
  if (!inside) p = vec2(-1e9);
  uint end = min(tile_offset[ti + 1u], pc.v.w);
  uint begin = min(tile_offset[ti], end);
  for (uint base = begin; base < end; base += kBatch) {
    load_batch(base, end);
    uint n = min(kBatch, end - base);
    for (uint k = 0u; k < n; ++k) {
      float t, z, cov;
      bool hit = batch_fragment(k, p, t, z, cov);
      float alpha = cov * opacity;
      // In front of the head (as the linked list's early depth test), and not too faint.
      if (hit && z < head_z && alpha >= 1.0 / 1024.0) {
        // Level of detail: this fragment stands for `density` fibres, whose transmittance multiplies.
        if (density != 1.0) alpha = 1.0 - pow(max(1.0 - alpha, 0.0), density);
        uint d = floatBitsToUint(z), id = s_id[k], ta = packHalf2x16(vec2(t, alpha));
        if (!before(d, id, best_depth[K - 1u], best_id[K - 1u])) {
          // Behind the K nearest: straight to the tail (the common case once the slots fill),
          // with the colour and alpha it would have if it were evicted from the slots later (its
          // packed t and alpha): which way a fragment reaches the tail depends on the list's order,
          // which the binning atomics change from run to run.
          vec2 q = unpackHalf2x16(ta);
          add_tail(segment_color(id, q.x), q.y);
          continue;
        }
        // Insertion by a pass of compare-and-swap over the sorted slots: what is left in
        // (d, id, ta) afterwards is the farthest of the K + 1, for the tail.
        for (uint j = 0u; j < K; ++j) {
          bool b = before(d, id, best_depth[j], best_id[j]);
          uint sd = best_depth[j], si = best_id[j], st = best_ta[j];
          best_depth[j] = b ? d : sd;
          best_id[j] = b ? id : si;
          best_ta[j] = b ? ta : st;
          d = b ? sd : d;
          id = b ? si : id;
          ta = b ? st : ta;
        }
        if (d != kEmpty) {
          vec2 out_ta = unpackHalf2x16(ta);
          add_tail(segment_color(id, out_ta.x), out_ta.y);
        }
      }
    }
  }
  if (!inside) return;

  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  for (uint j = 0u; j < K; ++j) {
    if (best_depth[j] == kEmpty) break;
    vec2 ta = unpackHalf2x16(best_ta[j]);
    float a = clamp(ta.y, 0.0, 1.0);
    color += transmittance * a * shade_fragment(best_id[j], ta.x);
    transmittance *= 1.0 - a;
  }
  write_pixel(px, color, transmittance, best_depth[0] != kEmpty ? best_id[0] : kNoFragment);
}
