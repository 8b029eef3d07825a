#version 450
// Resolves the per-pixel linked lists: the K nearest fragments (by depth, then segment id, then
// colour, a total order, so the image does not depend on the order the GPU appended fragments)
// are sorted and blended front to back; the fragments behind them (the tail) are accumulated in
// arbitrary order as an alpha-weighted average colour with the product of their transmittances,
// both in integer fixed point so the sums are exact whatever the order. The opaque head image
// (background included) goes behind everything. Also writes the AOV: the nearest fragment's
// projected strand direction and the pixel's hair coverage.
#extension GL_GOOGLE_include_directive : require
#include "hair_common.glsl"
#include "ppll.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
// y: first row of the band being resolved, z: one past its last row (the hair is drawn in
// horizontal bands when the node pool cannot hold the whole frame).
layout(push_constant) uniform Push { uvec4 v; } pc;
layout(constant_id = 0) const uint K = 8;

layout(set = 0, binding = 9) uniform sampler2D head_color;
layout(std430, set = 0, binding = 10) writeonly buffer OutColor { vec4 out_color[]; };
layout(std430, set = 0, binding = 11) writeonly buffer OutAov { vec2 out_aov[]; };

const float kTailColorScale = 1024.0;
const float kTailAlphaScale = 4096.0;
const float kTailLogScale = 1024.0;
const uint kTailLogLimit = 40u * 1024u;  // transmittance e^-40: nothing left to add

bool before(Node a, Node b) {
  uint da = floatBitsToUint(a.depth), db = floatBitsToUint(b.depth);  // depths are >= 0
  if (da != db) return da < db;
  if (a.id != b.id) return a.id < b.id;
  if (a.rg != b.rg) return a.rg < b.rg;
  return a.ba < b.ba;
}

Node best[K];
uint tail_rgb[3];
uint tail_alpha;
uint tail_log;

void add_tail(Node n) {
  vec2 rg = unpackHalf2x16(n.rg);
  vec2 ba = unpackHalf2x16(n.ba);
  float a = clamp(ba.y, 0.0, 1.0);
  vec3 c = clamp(vec3(rg, ba.x), vec3(0.0), vec3(64.0));
  tail_rgb[0] += uint(c.r * a * kTailColorScale + 0.5);
  tail_rgb[1] += uint(c.g * a * kTailColorScale + 0.5);
  tail_rgb[2] += uint(c.b * a * kTailColorScale + 0.5);
  tail_alpha += uint(a * kTailAlphaScale + 0.5);
  if (tail_log < kTailLogLimit) tail_log += uint(-log(max(1.0 - a, 1e-4)) * kTailLogScale + 0.5);
}

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy) + ivec2(0, int(pc.v.y));
  ivec2 size = ivec2(frame.cam[1].viewport.xy);
  if (px.x >= size.x || px.y >= min(size.y, int(pc.v.z))) return;
  uint pixel = uint(px.y * size.x + px.x);

  tail_rgb[0] = 0u; tail_rgb[1] = 0u; tail_rgb[2] = 0u;
  tail_alpha = 0u;
  tail_log = 0u;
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
  if (tail_alpha > 0u) {
    float tail_a = 1.0 - exp(-float(tail_log) / kTailLogScale);
    vec3 tail_c = vec3(tail_rgb[0], tail_rgb[1], tail_rgb[2]) / kTailColorScale /
                  (float(tail_alpha) / kTailAlphaScale);
    color += transmittance * tail_a * tail_c;
    transmittance *= 1.0 - tail_a;
  }
  vec4 behind = texelFetch(head_color, px, 0);
  out_color[pixel] = vec4(color + transmittance * behind.rgb, 1.0 - transmittance * (1.0 - behind.a));

  float angle = 0.0;
  if (count > 0u) {
    // Direction of the nearest fragment's segment in pixel coordinates (x right, y down rows),
    // folded into [0, pi).
    uint id = best[0].id;
    CameraGPU c = frame.cam[1];
    vec4 a0 = c.view_proj * vec4(points[id].xyz, 1.0);
    vec4 a1 = c.view_proj * vec4(points[id + 1u].xyz, 1.0);
    vec2 d = (a1.xy / max(a1.w, 1e-6) - a0.xy / max(a0.w, 1e-6)) * c.viewport.xy;
    if (dot(d, d) > 0.0) {
      angle = atan(d.y, d.x);
      if (angle < 0.0) angle += 3.14159265358979;
      if (angle >= 3.14159265358979) angle -= 3.14159265358979;
    }
  }
  out_aov[pixel] = vec2(angle, 1.0 - transmittance);
}
