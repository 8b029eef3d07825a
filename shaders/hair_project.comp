#version 450
// Compute rasteriser, pass 1 (one invocation per strand point): projects the point for the
// camera pc.v.x and counts, for the segment it starts, the tiles its ribbon can touch. For the
// view camera it also shades the point (key-light visibility from the opacity map and the head
// map, Kajiya-Kay or Marschner), which the fragments behind the K nearest interpolate.
#extension GL_GOOGLE_include_directive : require
#include "hair_tiles.glsl"
#include "shadow_lookup.glsl"
#include "hair_shading.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = COIF_BINDING_POINT_SHADE) writeonly buffer PointShade { uvec4 point_shade[]; };

void main() {
  uint q = gl_GlobalInvocationID.x;
  if (q >= frame.counts.z) return;
  CameraGPU c = frame.cam[pc.v.x];
  uvec4 packed = pack_proj(project_point(c, points[q]));
  projected[q] = packed;
  if (pc.v.x == 1u) {
    vec3 T = point_tangent(q);
    float vis = key_light_visibility(points[q].xyz, 0.0);
    vec3 shaded = shade_hair(points[q].xyz, T, fibre_base_color(q), vis);
    point_shade[q] = uvec4(packHalf2x16(T.xy), packHalf2x16(vec2(T.z, vis)), packHalf2x16(shaded.rg),
                           packHalf2x16(vec2(shaded.b, 0.0)));
  }
  if (!is_segment_start(q)) return;
  // Binned from the packed values, exactly as hair_tile_bin.comp will see them: both passes must
  // find the same tiles, or a tile's entries would spill into the next tile's.
  Proj a = unpack_proj(packed), b = unpack_proj(pack_proj(project_point(c, points[q + 1u])));
  uvec2 tiles = pc.v.yz, lo, hi;
  float reach;
  if (!segment_tile_box(a, b, c.viewport.xy, tiles, lo, hi, reach)) return;
  for (uint ty = lo.y; ty <= hi.y; ++ty)
    for (uint tx = lo.x; tx <= hi.x; ++tx)
      if (segment_touches_tile(a, b, reach, uvec2(tx, ty))) atomicAdd(tile_count[ty * tiles.x + tx], 1u);
}
