// The compute rasteriser's shared part (hair_project.comp, hair_tile_scan.comp,
// hair_tile_bin.comp, hair_raster.comp, hair_opacity.comp): every strand point projected once
// into window coordinates, and every segment (points q, q + 1 of one strand) binned to the
// COIF_TILE_SIZE^2-pixel tiles its ribbon can touch. The bins are one list laid out by a count
// pass, a prefix sum and a fill pass, so memory is exactly the (tile, segment) pairs.
// The same passes run for the key light (frame.cam[0], its opacity map) and the view
// (frame.cam[1]), each with its own buffers (its own descriptor set).
#ifndef COIF_HAIR_TILES_GLSL
#define COIF_HAIR_TILES_GLSL
#include "hair_common.glsl"

// x: camera (0 key light, 1 view), y, z: tiles across and down, w: pass flags.
layout(push_constant) uniform Push { uvec4 v; } pc;

// Per point: floatBitsToUint(window x, window y, depth in [0, 1]), packHalf2x16(half the drawn
// ribbon width in pixels, real / drawn width). Depth kInvalidDepth: behind the eye.
layout(std430, set = 0, binding = COIF_BINDING_PROJECTED) buffer Projected { uvec4 projected[]; };
layout(std430, set = 0, binding = COIF_BINDING_TILE_COUNT) buffer TileCount { uint tile_count[]; };
layout(std430, set = 0, binding = COIF_BINDING_TILE_OFFSET) buffer TileOffset { uint tile_offset[]; };
layout(std430, set = 0, binding = COIF_BINDING_TILE_LIST) buffer TileList { uint tile_list[]; };

const float kInvalidDepth = -8.0;

struct Proj {
  vec2 xy;         // window pixels, y down the rows (as gl_FragCoord)
  float z;         // window depth
  float half_px;   // half the drawn width
  float coverage;  // real width / drawn width, <= 1
};

// The ribbon of hair_ribbon.glsl at point p: at least lens.w pixels wide, coverage the rest.
Proj project_point(CameraGPU c, vec4 P) {
  vec4 clip = c.view_proj * vec4(P.xyz, 1.0);
  Proj r;
  float w = max(clip.w, 1e-6);
  r.xy = (clip.xy / w * 0.5 + 0.5) * c.viewport.xy;
  r.z = clip.w > 1e-6 ? clip.z / w : kInvalidDepth;
  float real_px = 2.0 * P.w * 0.5 * c.viewport.y * c.lens.z / w;
  float drawn_px = max(real_px, c.lens.w);
  r.half_px = 0.5 * drawn_px;
  r.coverage = drawn_px > 0.0 ? real_px / drawn_px : 0.0;
  return r;
}

uvec4 pack_proj(Proj p) {
  return uvec4(floatBitsToUint(p.xy.x), floatBitsToUint(p.xy.y), floatBitsToUint(p.z),
               packHalf2x16(vec2(p.half_px, p.coverage)));
}

Proj unpack_proj(uvec4 u) {
  Proj p;
  p.xy = vec2(uintBitsToFloat(u.x), uintBitsToFloat(u.y));
  p.z = uintBitsToFloat(u.z);
  vec2 hc = unpackHalf2x16(u.w);
  p.half_px = hc.x;
  p.coverage = hc.y;
  return p;
}

// The tiles [lo, hi] (inclusive) of the bounding box of segment a-b's ribbon, and false when it
// reaches no pixel of the target (behind the eye, outside the depth range or the image).
bool segment_tile_box(Proj a, Proj b, vec2 size, uvec2 tiles, out uvec2 lo, out uvec2 hi,
                      out float reach) {
  lo = uvec2(0u);
  hi = uvec2(0u);
  // Half the drawn width, the half-pixel edge margin and half a pixel of slack.
  reach = max(a.half_px, b.half_px) + 1.0;
  if (a.z == kInvalidDepth || b.z == kInvalidDepth) return false;
  if ((a.z < 0.0 && b.z < 0.0) || (a.z > 1.0 && b.z > 1.0)) return false;
  vec2 l = min(a.xy, b.xy) - reach, h = max(a.xy, b.xy) + reach;
  if (h.x < 0.0 || h.y < 0.0 || l.x >= size.x || l.y >= size.y) return false;
  lo = uvec2(clamp(ivec2(floor(l / float(COIF_TILE_SIZE))), ivec2(0), ivec2(tiles) - 1));
  hi = uvec2(clamp(ivec2(floor(h / float(COIF_TILE_SIZE))), ivec2(0), ivec2(tiles) - 1));
  return true;
}

// Whether the ribbon can reach tile t: the distance from the tile's centre to the segment
// against the tile's half diagonal plus the ribbon's reach (the box alone over-counts diagonal
// segments about twice).
bool segment_touches_tile(Proj a, Proj b, float reach, uvec2 t) {
  const float half_tile = 0.5 * float(COIF_TILE_SIZE);
  vec2 centre = (vec2(t) + 0.5) * float(COIF_TILE_SIZE);
  vec2 d = b.xy - a.xy;
  float l2 = dot(d, d);
  float s = l2 > 1e-12 ? clamp(dot(centre - a.xy, d) / l2, 0.0, 1.0) : 0.0;
  vec2 off = abs(centre - (a.xy + s * d));
  return max(off.x, off.y) <= half_tile + reach && length(off) <= 1.41421357 * half_tile + reach;
}

bool is_segment_start(uint q) { return (point_info[q] & 2u) == 0u; }

#endif
