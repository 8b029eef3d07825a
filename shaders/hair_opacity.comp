#version 450
// Compute rasteriser, pass 4 for the key light: one workgroup per tile of the deep opacity map
// (opacity_map.glsl), one invocation per texel. A first sweep over the tile's segments finds the
// first fibre along the texel's ray; a second sums, per depth interval behind it, the fibres'
// coverage (times the fibres each drawn strand stands for), their depths and squared depths,
// from which the texel keeps each interval's count, mean depth and spread. Sums in registers, one
// invocation per texel: no atomics, and the same map whatever the order of the tile's list.
#extension GL_GOOGLE_include_directive : require
#define COIF_OPACITY_WRITER
#include "tile_batch.glsl"
#include "opacity_map.glsl"

layout(local_size_x = COIF_TILE_SIZE, local_size_y = COIF_TILE_SIZE) in;

void main() {
  uvec2 tile = gl_WorkGroupID.xy;
  uint ti = tile.y * pc.v.y + tile.x;
  ivec2 px = ivec2(tile * uint(COIF_TILE_SIZE) + gl_LocalInvocationID.xy);
  ivec2 size = ivec2(frame.cam[0].viewport.xy);
  bool inside = px.x < size.x && px.y < size.y;
  vec2 p = vec2(px) + 0.5;
  float range = frame.shadow.z;  // cm of light depth per unit of window depth
  float density = frame.model.x;

  uint end = min(tile_offset[ti + 1u], pc.v.w);
  uint begin = min(tile_offset[ti], end);
  // Texels past the map's edge take part in the loads but are hit by nothing (uniform loops).
  if (!inside) p = vec2(-1e9);
  float first = 2.0;  // window depth of the first fibre (> 1: none)
  for (uint base = begin; base < end; base += kBatch) {
    load_batch(base, end);
    uint n = min(kBatch, end - base);
    for (uint k = 0u; k < n; ++k) {
      float t, z, cov;
      bool hit = batch_fragment(k, p, t, z, cov) && cov >= 1.0 / 1024.0;
      first = hit ? min(first, z) : first;
    }
  }
  float count[COIF_OPACITY_LAYERS], sum_d[COIF_OPACITY_LAYERS], sum_d2[COIF_OPACITY_LAYERS];
  for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); ++l) {
    count[l] = 0.0;
    sum_d[l] = 0.0;
    sum_d2[l] = 0.0;
  }
  for (uint base = begin; base < end; base += kBatch) {
    load_batch(base, end);
    uint n = min(kBatch, end - base);
    for (uint k = 0u; k < n; ++k) {
      float t, z, cov;
      bool hit = batch_fragment(k, p, t, z, cov) && cov >= 1.0 / 1024.0;
      float d = max(z - first, 0.0) * range;
      uint layer = opacity_layer(d);
      float c = hit ? cov * density : 0.0;
      // Constant indices only (the loop unrolls): the sums stay in registers.
      for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); ++l) {
        float m = l == layer ? c : 0.0;
        count[l] += m;
        sum_d[l] += m * d;
        sum_d2[l] += m * d * d;
      }
    }
  }
  if (!inside) return;
  uint texel = uint(px.y * size.x + px.x) * kOpacityStride;
  opacity[texel] = floatBitsToUint(first <= 1.0 ? first * range : uintBitsToFloat(0x7f800000u));
  for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); ++l) {
    float mean = count[l] > 0.0 ? sum_d[l] / count[l] : 0.0;
    opacity[texel + 1u + l] = packHalf2x16(vec2(count[l], mean));
  }
  for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); l += 2u) {
    float s[2];
    for (uint i = 0u; i < 2u; ++i) {
      float c = count[l + i];
      float mean = c > 0.0 ? sum_d[l + i] / c : 0.0;
      s[i] = c > 0.0 ? sqrt(max(sum_d2[l + i] / c - mean * mean, 0.0)) : 0.0;
    }
    opacity[texel + 1u + uint(COIF_OPACITY_LAYERS) + l / 2u] = packHalf2x16(vec2(s[0], s[1]));
  }
  for (uint i = 1u + uint(COIF_OPACITY_LAYERS) + uint(COIF_OPACITY_LAYERS) / 2u; i < kOpacityStride; ++i)
    opacity[texel + i] = 0u;
}
