#version 450
// Preview pass: each pixel's key names the nearest segment or head triangle; its colour is the
// shaded colour of the segment's ends mixed at the pixel centre's projection onto the segment,
// or the triangle's vertex colours at the centre's barycentric coordinates.
layout(local_size_x = 8, local_size_y = 8) in;
#include "preview_common.glsl"

float edge(vec2 a, vec2 b, vec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

vec4 unpack_linear(uint c) { return unpackUnorm4x8(c); }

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
    Projected a = project(1u, points[id].xyz), b = project(1u, points[id + 1u].xyz);
    vec2 d = b.px - a.px;
    float dd = dot(d, d);
    float t = dd > 1e-12 ? clamp(dot(c - a.px, d) / dd, 0.0, 1.0) : 0.0;
    rgba = mix(unpack_linear(colors[id]), unpack_linear(colors[id + 1u]), t);
  } else {
    if (frame.skin.w > 0.5) {
      out_pixels[pixel] = frame.extra.x;
      return;
    }
    uint tri = id - frame.counts.x;
    uint i0 = head_indices[3u * tri], i1 = head_indices[3u * tri + 1u], i2 = head_indices[3u * tri + 2u];
    Projected p0 = project(1u, head_vertices[2u * i0].xyz);
    Projected p1 = project(1u, head_vertices[2u * i1].xyz);
    Projected p2 = project(1u, head_vertices[2u * i2].xyz);
    float area = edge(p0.px, p1.px, p2.px);
    float w0 = clamp(edge(p1.px, p2.px, c) / area, 0.0, 1.0), w1 = clamp(edge(p2.px, p0.px, c) / area, 0.0, 1.0);
    float w2 = clamp(1.0 - w0 - w1, 0.0, 1.0);
    uint n = frame.counts.x;
    rgba = w0 * unpack_linear(colors[n + i0]) + w1 * unpack_linear(colors[n + i1]) +
           w2 * unpack_linear(colors[n + i2]);
  }
  out_pixels[pixel] = packUnorm4x8(vec4(rgba.rgb, 1.0));
}
