#version 450
// Preview pass: every hair segment as a 1-pixel line (one pixel per pixel row or column along
// its major axis, so lines are 8-connected), depth interpolated along it, into the shadow map
// (mode 0) or the view's keys (mode 1) with atomicMin. One invocation per point; a strand's
// last point starts no segment.
layout(local_size_x = 64) in;
#include "preview_common.glsl"
layout(push_constant) uniform Push { uint mode; } pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= frame.counts.x) return;
  vec4 a = points[i];
  if ((floatBitsToUint(a.w) & kLast) != 0u) return;
  vec4 b = points[i + 1u];
  Projected pa = project(pc.mode, a.xyz), pb = project(pc.mode, b.xyz);
  if (!pa.valid || !pb.valid) return;
  vec2 size = pc.mode == 0u ? vec2(frame.sizes.z) : vec2(frame.sizes.xy);
  // Clip the segment to the image (Liang-Barsky) so no step is spent off screen.
  vec2 d = pb.px - pa.px;
  float t0 = 0.0, t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    float p0 = axis == 0 ? pa.px.x : pa.px.y, dd = axis == 0 ? d.x : d.y;
    float hi = axis == 0 ? size.x : size.y;
    if (abs(dd) < 1e-9) {
      if (p0 < 0.0 || p0 >= hi) return;
    } else {
      float ta = (0.0 - p0) / dd, tb = (hi - 1e-3 - p0) / dd;
      t0 = max(t0, min(ta, tb));
      t1 = min(t1, max(ta, tb));
    }
  }
  if (t0 > t1) return;
  // One pixel per pixel row (or column) along the major axis, the minor coordinate taken at
  // that row's centre: no gaps where an end falls exactly on a pixel boundary.
  bool x_major = abs(d.x) >= abs(d.y);
  float a_m = x_major ? pa.px.x : pa.px.y, d_m = x_major ? d.x : d.y;
  float m_lo = a_m + d_m * (d_m >= 0.0 ? t0 : t1), m_hi = a_m + d_m * (d_m >= 0.0 ? t1 : t0);
  int first = int(floor(m_lo)), last = min(int(floor(m_hi)), first + 8192);
  ivec2 hi_px = ivec2(size) - 1;
  for (int m = first; m <= last; ++m) {
    float t = abs(d_m) > 1e-6 ? clamp((float(m) + 0.5 - a_m) / d_m, t0, t1) : 0.5 * (t0 + t1);
    ivec2 px = clamp(ivec2(floor(pa.px + d * t)), ivec2(0), hi_px);
    if (x_major) px.x = clamp(m, 0, hi_px.x);
    else px.y = clamp(m, 0, hi_px.y);
    write_key(pc.mode, px, make_key(pc.mode, mix(pa.depth, pb.depth, t), i));
  }
}
