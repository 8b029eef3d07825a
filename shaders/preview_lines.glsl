// Preview pass: every hair segment as a 1-pixel line (one pixel per pixel row or column along
// its major axis, so lines are 8-connected, the minor coordinate taken at that row's centre so
// no pixel is skipped where an end falls on a pixel boundary), depth interpolated along it,
// kept by write_key. The light pass projects the points itself (it runs once per scene and
// light); the view pass reads this frame's projection from `screen`. One invocation per point;
// a strand's last point starts no segment. Included by preview_lines_{light,view}.comp.
layout(local_size_x = 64) in;
#include "preview_common.glsl"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= frame.counts.x) return;
  if ((floatBitsToUint(points[i].w) & kLast) != 0u) return;
#if PREVIEW_LIGHT
  Projected pa = project(0u, points[i].xyz), pb = project(0u, points[i + 1u].xyz);
  vec3 a = vec3(pa.px, pa.depth), b = vec3(pb.px, pb.depth);
#else
  vec3 a = screen[i].xyz, b = screen[i + 1u].xyz;
  if (a.z < 0.0 || b.z < 0.0) return;  // behind the eye
#endif
  vec2 size = raster_size();
  // Clip the segment to the image (Liang-Barsky) so no step is spent off screen.
  vec2 d = b.xy - a.xy;
  float t0 = 0.0, t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    float p0 = a[axis], dd = d[axis], hi = size[axis];
    if (abs(dd) < 1e-9) {
      if (p0 < 0.0 || p0 >= hi) return;
    } else {
      float ta = -p0 / dd, tb = (hi - 1e-3 - p0) / dd;
      t0 = max(t0, min(ta, tb));
      t1 = min(t1, max(ta, tb));
    }
  }
  if (t0 > t1) return;
  int major = abs(d.x) >= abs(d.y) ? 0 : 1, minor = 1 - major;
  float a_m = a[major], d_m = d[major];
  float m_lo = a_m + d_m * (d_m >= 0.0 ? t0 : t1), m_hi = a_m + d_m * (d_m >= 0.0 ? t1 : t0);
  int first = int(floor(m_lo)), last = min(int(floor(m_hi)), first + 8192);
  ivec2 hi_px = ivec2(size) - 1;
  bool flat_seg = abs(d_m) <= 1e-6;
  float dt = flat_seg ? 0.0 : 1.0 / d_m;
  float t = flat_seg ? 0.5 * (t0 + t1) : (float(first) + 0.5 - a_m) * dt;
  float dz = b.z - a.z;
  for (int m = first; m <= last; ++m, t += dt) {
    float tc = clamp(t, t0, t1);
    ivec2 px;
    px[major] = clamp(m, 0, hi_px[major]);
    px[minor] = clamp(int(floor(a[minor] + d[minor] * tc)), 0, hi_px[minor]);
    write_key(px, make_key(a.z + dz * tc, i));
  }
}
