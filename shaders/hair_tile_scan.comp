#version 450
// Compute rasteriser, pass 2 (one workgroup): the exclusive prefix sum of the tiles' segment
// counts gives each tile its first entry in the one list (tile_offset[tiles] is the total, read
// back by the host to size the list), and resets the counts to serve as the fill pass's cursors.
#extension GL_GOOGLE_include_directive : require
#include "hair_tiles.glsl"

layout(local_size_x = 256) in;
shared uint sums[256];

void main() {
  uint n = pc.v.y * pc.v.z;
  uint i = gl_LocalInvocationID.x;
  uint chunk = (n + 255u) / 256u;
  uint b = min(i * chunk, n), e = min(b + chunk, n);
  uint s = 0u;
  for (uint j = b; j < e; ++j) s += tile_count[j];
  sums[i] = s;
  barrier();
  // Hillis-Steele inclusive scan of the 256 chunk sums.
  for (uint off = 1u; off < 256u; off <<= 1) {
    uint v = i >= off ? sums[i - off] : 0u;
    barrier();
    sums[i] += v;
    barrier();
  }
  uint run = i == 0u ? 0u : sums[i - 1u];
  for (uint j = b; j < e; ++j) {
    uint count = tile_count[j];
    tile_offset[j] = run;
    run += count;
    tile_count[j] = 0u;
  }
  if (i == 255u) tile_offset[n] = sums[255];
}
