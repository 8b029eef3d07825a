#version 450
// Preview pass: the head's triangles (both sides) into the shadow map (mode 0) or the view's
// keys (mode 1): pixel centres inside the triangle by edge functions, depth interpolated
// barycentrically. One invocation per triangle.
layout(local_size_x = 64) in;
#include "preview_common.glsl"
layout(push_constant) uniform Push { uint mode; } pc;

float edge(vec2 a, vec2 b, vec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

void main() {
  uint t = gl_GlobalInvocationID.x;
  if (t >= frame.counts.z) return;
  uint i0 = head_indices[3u * t], i1 = head_indices[3u * t + 1u], i2 = head_indices[3u * t + 2u];
  Projected p0 = project(pc.mode, head_vertices[2u * i0].xyz);
  Projected p1 = project(pc.mode, head_vertices[2u * i1].xyz);
  Projected p2 = project(pc.mode, head_vertices[2u * i2].xyz);
  if (!p0.valid || !p1.valid || !p2.valid) return;
  float area = edge(p0.px, p1.px, p2.px);
  if (abs(area) < 1e-8) return;
  vec2 size = pc.mode == 0u ? vec2(frame.sizes.z) : vec2(frame.sizes.xy);
  vec2 lo = max(floor(min(min(p0.px, p1.px), p2.px) - 0.5), vec2(0.0));
  vec2 hi = min(ceil(max(max(p0.px, p1.px), p2.px) - 0.5), size - 1.0);
  if (lo.x > hi.x || lo.y > hi.y) return;
  uint id = frame.counts.x + t;
  for (float y = lo.y; y <= hi.y; y += 1.0)
    for (float x = lo.x; x <= hi.x; x += 1.0) {
      vec2 c = vec2(x + 0.5, y + 0.5);
      float w0 = edge(p1.px, p2.px, c) / area, w1 = edge(p2.px, p0.px, c) / area;
      float w2 = 1.0 - w0 - w1;
      if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
      float depth = w0 * p0.depth + w1 * p1.depth + w2 * p2.depth;
      write_key(pc.mode, ivec2(x, y), make_key(pc.mode, depth, id));
    }
}
