#version 450
// Compute rasteriser, pass 4 for the key light: one workgroup per tile of the deep opacity map
// (opacity_map.glsl), one invocation per texel. A first sweep over the tile's segments finds the
// first fibre along the texel's ray; a second sums, per depth interval behind it, the fibres'
// coverage (times the fibres each drawn strand stands for), their depths and squared depths,
// from which the texel keeps each interval's count, mean depth and spread. Integer sums in
// registers, one invocation per texel: no atomics, and the same map whatever the order of the
// tile's list.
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
  // Sums in 64-bit fixed point (two uints with carry), not floats: the tile's list is filled in
  // the order the binning atomics give, and float sums in that order differ from run to run in
  // their last bits (two renders of one scene were not bit-identical). Integer sums do not depend
  // on the order. Coverage in 1/256 of a fibre; the depth as its place in its interval (interval
  // k >= 1 is [w, 2w) with w = 0.04 * 2^(k-1), interval 0 is [0, 0.04); the last runs on, to 16 w)
  // in 1/1024 of the interval's width.
  uvec2 sum_c[COIF_OPACITY_LAYERS], sum_cu[COIF_OPACITY_LAYERS], sum_cu2[COIF_OPACITY_LAYERS];
  for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); ++l) {
    sum_c[l] = uvec2(0u);
    sum_cu[l] = uvec2(0u);
    sum_cu2[l] = uvec2(0u);
  }
  for (uint base = begin; base < end; base += kBatch) {
    load_batch(base, end);
    uint n = min(kBatch, end - base);
    for (uint k = 0u; k < n; ++k) {
      float t, z, cov;
      bool hit = batch_fragment(k, p, t, z, cov) && cov >= 1.0 / 1024.0;
      float d = max(z - first, 0.0) * range;
      uint layer = opacity_layer(d);
      uint cq = hit ? uint(round(cov * density * 256.0)) : 0u;
      uint uq = uint(round(clamp((d - opacity_layer_start(layer)) / opacity_layer_width(layer), 0.0,
                                 16.0) * 1024.0));
      // Constant indices only (the loop unrolls): the sums stay in registers.
      for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); ++l) {
        uint m = l == layer ? cq : 0u;
        add_fixed(sum_c[l], 1u, m);
        add_fixed(sum_cu[l], m, uq);
        add_fixed(sum_cu2[l], m, uq * uq);
      }
    }
  }
  float count[COIF_OPACITY_LAYERS], mean_d[COIF_OPACITY_LAYERS], spread_d[COIF_OPACITY_LAYERS];
  for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); ++l) {
    float c = fixed_to_float(sum_c[l]);
    float w = opacity_layer_width(l);
    float mu = c > 0.0 ? fixed_to_float(sum_cu[l]) / (c * 1024.0) : 0.0;
    float mu2 = c > 0.0 ? fixed_to_float(sum_cu2[l]) / (c * 1048576.0) : 0.0;
    count[l] = c / 256.0;
    mean_d[l] = c > 0.0 ? opacity_layer_start(l) + w * mu : 0.0;
    spread_d[l] = c > 0.0 ? w * sqrt(max(mu2 - mu * mu, 0.0)) : 0.0;
  }
  if (!inside) return;
  uint texel = uint(px.y * size.x + px.x) * kOpacityStride;
  opacity[texel] = floatBitsToUint(first <= 1.0 ? first * range : uintBitsToFloat(0x7f800000u));
  for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); ++l)
    opacity[texel + 1u + l] = packHalf2x16(vec2(count[l], mean_d[l]));
  for (uint l = 0u; l < uint(COIF_OPACITY_LAYERS); l += 2u)
    opacity[texel + 1u + uint(COIF_OPACITY_LAYERS) + l / 2u] =
        packHalf2x16(vec2(spread_d[l], spread_d[l + 1u]));
  for (uint i = 1u + uint(COIF_OPACITY_LAYERS) + uint(COIF_OPACITY_LAYERS) / 2u; i < kOpacityStride; ++i)
    opacity[texel + i] = 0u;
}
