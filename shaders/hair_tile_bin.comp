#version 450
// Compute rasteriser, pass 3 (one invocation per strand point): writes the segment the point
// starts into the list of every tile its ribbon can touch, at the place the prefix sum gave.
// The order inside a tile's list depends on the GPU's scheduling; the rasteriser's result does
// not (its K nearest are ordered by depth and segment id, its tail sums are integer).
#extension GL_GOOGLE_include_directive : require
#include "hair_tiles.glsl"

layout(local_size_x = 64) in;

void main() {
  uint q = gl_GlobalInvocationID.x;
  if (q >= frame.counts.z || !is_segment_start(q)) return;
  CameraGPU c = frame.cam[pc.v.x];
  Proj a = unpack_proj(projected[q]), b = unpack_proj(projected[q + 1u]);
  uvec2 tiles = pc.v.yz, lo, hi;
  float reach;
  if (!segment_tile_box(a, b, c.viewport.xy, tiles, lo, hi, reach)) return;
  for (uint ty = lo.y; ty <= hi.y; ++ty)
    for (uint tx = lo.x; tx <= hi.x; ++tx) {
      if (!segment_touches_tile(a, b, reach, uvec2(tx, ty))) continue;
      uint t = ty * tiles.x + tx;
      uint index = tile_offset[t] + atomicAdd(tile_count[t], 1u);
      if (index < pc.v.w) tile_list[index] = q;  // past the capacity: counted, the host grows it
    }
}
