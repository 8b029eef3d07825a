#version 450
// Preview pass: each pixel's key names the nearest segment or head triangle; its colour is the
// shaded colour of the segment's ends mixed at the pixel centre's projection onto the segment,
// or the triangle's vertex colours at the centre's barycentric coordinates (from `screen`).
layout(local_size_x = 8, local_size_y = 8) in;
#include "preview_common.glsl"

float edge(vec2 a, vec2 b, vec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

vec4 unpack_linear(float bits) { return unpackUnorm4x8(floatBitsToUint(bits)); }

void main() {
  uvec2 px = gl_GlobalInvocationID.xy;
  if (px.x >= frame.sizes.x || px.y >= frame.sizes.y) return;
  uint pixel = px.y * frame.sizes.x + px.x;
  uint key = keys[pixel];
  if (key == kEmpty) {
    out_pixels[pixel] = frame.extra.x;
    return;
  }
  uint id = key & ((1u << frame.sizes.w) - 1u);
  vec2 c = vec2(px) + 0.5;
  vec4 rgba;
  if (id < frame.counts.x) {
    vec4 a = screen[id], b = screen[id + 1u];
    vec2 d = b.xy - a.xy;
    float dd = dot(d, d);
    float t = dd > 1e-12 ? clamp(dot(c - a.xy, d) / dd, 0.0, 1.0) : 0.0;
    rgba = mix(unpack_linear(a.w), unpack_linear(b.w), t);
  } else {
    if (frame.skin.w > 0.5) {
      out_pixels[pixel] = frame.extra.x;
      return;
    }
    uint tri = id - frame.counts.x;
    uint i0 = head_indices[3u * tri], i1 = head_indices[3u * tri + 1u], i2 = head_indices[3u * tri + 2u];
    uint n = frame.counts.x;
    vec4 p0 = screen[n + i0], p1 = screen[n + i1], p2 = screen[n + i2];
    float area = edge(p0.xy, p1.xy, p2.xy);
    float w0 = clamp(edge(p1.xy, p2.xy, c) / area, 0.0, 1.0), w1 = clamp(edge(p2.xy, p0.xy, c) / area, 0.0, 1.0);
    float w2 = clamp(1.0 - w0 - w1, 0.0, 1.0);
    rgba = w0 * unpack_linear(p0.w) + w1 * unpack_linear(p1.w) + w2 * unpack_linear(p2.w);
  }
  out_pixels[pixel] = packUnorm4x8(vec4(rgba.rgb, 1.0));
}
