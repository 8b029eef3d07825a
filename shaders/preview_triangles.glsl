// Preview pass: the head's triangles (both sides): pixel centres inside the triangle by edge
// functions, depth interpolated barycentrically, kept by write_key. One invocation per
// triangle. Included by preview_triangles_{light,view}.comp.
layout(local_size_x = 64) in;
#include "preview_common.glsl"

float edge(vec2 a, vec2 b, vec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

vec3 corner(uint v) {
#if PREVIEW_LIGHT
  Projected p = project(0u, head_vertices[2u * v].xyz);
  return vec3(p.px, p.depth);
#else
  return screen[frame.counts.x + v].xyz;
#endif
}

void main() {
  uint t = gl_GlobalInvocationID.x;
  if (t >= frame.counts.z) return;
  vec3 p0 = corner(head_indices[3u * t]), p1 = corner(head_indices[3u * t + 1u]),
       p2 = corner(head_indices[3u * t + 2u]);
  if (p0.z < 0.0 || p1.z < 0.0 || p2.z < 0.0) return;  // behind the eye
  float area = edge(p0.xy, p1.xy, p2.xy);
  if (abs(area) < 1e-8) return;
  vec2 size = raster_size();
  vec2 lo = max(floor(min(min(p0.xy, p1.xy), p2.xy) - 0.5), vec2(0.0));
  vec2 hi = min(ceil(max(max(p0.xy, p1.xy), p2.xy) - 0.5), size - 1.0);
  if (lo.x > hi.x || lo.y > hi.y) return;
  uint id = frame.counts.x + t;
  for (float y = lo.y; y <= hi.y; y += 1.0)
    for (float x = lo.x; x <= hi.x; x += 1.0) {
      vec2 c = vec2(x + 0.5, y + 0.5);
      float w0 = edge(p1.xy, p2.xy, c) / area, w1 = edge(p2.xy, p0.xy, c) / area;
      float w2 = 1.0 - w0 - w1;
      if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
      write_key(ivec2(x, y), make_key(w0 * p0.z + w1 * p1.z + w2 * p2.z, id));
    }
}
