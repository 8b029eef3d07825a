// The rasterising passes' inner loop (hair_raster.comp for the view, hair_opacity.comp for the
// key light): one workgroup per tile, one invocation per pixel. The tile's segments are loaded
// into shared memory a batch of COIF_TILE_SIZE^2 at a time (each invocation sets one up), then
// every invocation tests its pixel against each: the centre must lie between the segment's two
// end lines, each through an end point across the strand's screen tangent there (the central
// difference of its neighbours, as the linked-list path's quads are cut), so consecutive segments
// share their end line and a pixel at a joint belongs to exactly one of them, with no gap on the
// outside of a bend; and within half the drawn width plus half a pixel of the centre line. The
// coverage is the box-filtered edge times real / drawn width, as the linked-list path's
// fragment shader computes it.
#ifndef COIF_TILE_BATCH_GLSL
#define COIF_TILE_BATCH_GLSL
#include "hair_tiles.glsl"

const uint kBatch = uint(COIF_TILE_SIZE * COIF_TILE_SIZE);
shared vec4 s_line[kBatch];   // a.xy, b.xy - a.xy (pixels)
shared vec4 s_span[kBatch];   // 1 / |b - a|^2, 1 / |b - a|, depth at a, depth change to b
shared vec4 s_width[kBatch];  // half width at a, change to b, coverage at a, change to b
shared vec4 s_ends[kBatch];   // screen tangents at a and at b (the end lines' normals)
shared uint s_id[kBatch];     // the segment's first point
#ifdef COIF_TILE_BATCH_COLORS
layout(std430, set = 0, binding = COIF_BINDING_POINT_SHADE) readonly buffer PointShade { uvec4 point_shade[]; };
shared vec3 s_color[kBatch];  // shaded colour at a
shared vec3 s_dcolor[kBatch]; // change to b

vec3 point_shaded(uint q) {
  uvec4 u = point_shade[q];
  return vec3(unpackHalf2x16(u.z), unpackHalf2x16(u.w).x);
}
#endif

// Loads entries [base, base + kBatch) of the tile list (clamped to end). Called in uniform
// control flow by the whole workgroup.
void load_batch(uint base, uint end) {
  barrier();  // the previous batch is consumed
  uint i = gl_LocalInvocationIndex;
  if (base + i < end) {
    uint q = tile_list[base + i];
    Proj a = unpack_proj(projected[q]), b = unpack_proj(projected[q + 1u]);
    vec2 d = b.xy - a.xy;
    float l2 = dot(d, d);
    s_line[i] = vec4(a.xy, d);
    // A segment seen end-on covers no span: its depth is set out of range so it draws nothing.
    s_span[i] = l2 > 1e-8 ? vec4(1.0 / l2, inversesqrt(l2), a.z, b.z - a.z) : vec4(0.0, 0.0, -1.0, 0.0);
    s_width[i] = vec4(a.half_px, b.half_px - a.half_px, a.coverage, b.coverage - a.coverage);
    vec2 prev = (point_info[q] & 1u) != 0u ? a.xy : uintBitsToFloat(projected[q - 1u].xy);
    vec2 next = (point_info[q + 1u] & 2u) != 0u ? b.xy : uintBitsToFloat(projected[q + 2u].xy);
    s_ends[i] = vec4(b.xy - prev, next - a.xy);
    s_id[i] = q;
#ifdef COIF_TILE_BATCH_COLORS
    vec3 ca = point_shaded(q);
    s_color[i] = ca;
    s_dcolor[i] = point_shaded(q + 1u) - ca;
#endif
  }
  barrier();
}

// Segment k of the batch at pixel centre p: false when it misses; else its parameter t along
// the segment, its window depth and its coverage of the pixel (before the fibre's opacity).
// Every shared value is read first and the tests are selects, not branches: the reads stay
// uniform across the workgroup (one load on lavapipe instead of one per invocation).
bool batch_fragment(uint k, vec2 p, out float t, out float z, out float coverage) {
  vec4 line = s_line[k], span = s_span[k], width = s_width[k], ends = s_ends[k];
  vec2 rel = p - line.xy;
  bool between = dot(rel, ends.xy) >= 0.0 && dot(rel - line.zw, ends.zw) < 0.0;
  // Beyond an end (a pixel in the wedge of a bend) the distance is to the end point, so a sharp
  // bend cannot stretch the ribbon along the segment's line.
  float u = dot(rel, line.zw) * span.x;
  t = clamp(u, 0.0, 1.0);
  vec2 off = rel - t * line.zw;
  float dist = sqrt(dot(off, off));
  float edge = width.x + t * width.y + 0.5 - dist;
  coverage = min(edge, 1.0) * clamp(width.z + t * width.w, 0.0, 1.0);
  z = span.z + t * span.w;
  return between && edge > 0.0 && z >= 0.0 && z <= 1.0;
}

#endif
