#version 450
// Resolves the per-pixel linked lists: the K nearest fragments (by depth, then segment id, then
// colour, a total order, so the image does not depend on the order the GPU appended fragments)
// are sorted and blended front to back; the tail, the head behind and the AOV as in
// oit_blend.glsl.
#extension GL_GOOGLE_include_directive : require
#include "hair_common.glsl"
#include "ppll.glsl"
#include "oit_blend.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
// y: first row of the band being resolved, z: one past its last row (the hair is drawn in
// horizontal bands when the node pool cannot hold the whole frame).
layout(push_constant) uniform Push { uvec4 v; } pc;
layout(constant_id = 0) const uint K = 8;

bool before(Node a, Node b) {
  uint da = floatBitsToUint(a.depth), db = floatBitsToUint(b.depth);  // depths are >= 0
  if (da != db) return da < db;
  if (a.id != b.id) return a.id < b.id;
  if (a.rg != b.rg) return a.rg < b.rg;
  return a.ba < b.ba;
}

Node best[K];

void add_tail(Node n) {
  vec2 rg = unpackHalf2x16(n.rg);
  vec2 ba = unpackHalf2x16(n.ba);
  add_tail(vec3(rg, ba.x), ba.y);
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy) + ivec2(0, int(pc.v.y));
  ivec2 size = ivec2(frame.cam[1].viewport.xy);
  if (px.x >= size.x || px.y >= min(size.y, int(pc.v.z))) return;
  clear_tail();
  uint count = 0u;
  uint i = imageLoad(heads, px).r;
  // A list is never longer than the pool; the bound only guards against a corrupt pointer.
  for (uint guard = 0u; i != kNull && i < frame.counts.x && guard < frame.counts.x; ++guard) {
    Node n = nodes[i];
    i = n.next;
    if (count < K) {
      uint j = count++;
      while (j > 0u && before(n, best[j - 1u])) { best[j] = best[j - 1u]; --j; }
      best[j] = n;
    } else if (before(n, best[K - 1u])) {
      add_tail(best[K - 1u]);
      uint j = K - 1u;
      while (j > 0u && before(n, best[j - 1u])) { best[j] = best[j - 1u]; --j; }
      best[j] = n;
    } else {
      add_tail(n);
    }
  }

  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  for (uint j = 0u; j < count; ++j) {
    vec2 rg = unpackHalf2x16(best[j].rg);
    vec2 ba = unpackHalf2x16(best[j].ba);
    float a = clamp(ba.y, 0.0, 1.0);
    color += transmittance * a * vec3(rg, ba.x);
    transmittance *= 1.0 - a;
  }
  write_pixel(px, color, transmittance, count > 0u ? best[0].id : kNoFragment);
}
