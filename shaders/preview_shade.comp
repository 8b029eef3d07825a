#version 450
// Preview pass: shades every hair point (Kajiya-Kay diffuse and two specular lobes, the key
// light's visibility from the shadow map) and every head vertex (two-sided Lambert, shadowed),
// to packed sRGB; the resolve interpolates these along the winning segment or triangle.
// Shadow: the light depth below the first hair or head from the light (the nearest within a
// texel, shadow_near), times an optical depth per unit of it, bilinear over the 2x2 texels
// around the point.
layout(local_size_x = 64) in;
#include "preview_common.glsl"

float key_visibility(vec3 p) {
  if (frame.shadow.z < 0.5) return 1.0;
  Projected l = project(0u, p);
  vec2 f = l.px - 0.5;
  ivec2 base = ivec2(floor(f));
  vec2 w = f - vec2(base);
  int hi = int(frame.sizes.z) - 1;
  float vis = 0.0;
  for (int dy = 0; dy <= 1; ++dy)
    for (int dx = 0; dx <= 1; ++dx) {
      ivec2 t = clamp(base + ivec2(dx, dy), ivec2(0), ivec2(hi));
      uint k = shadow_near[uint(t.y) * frame.sizes.z + uint(t.x)];
      float below = k == kEmpty ? 0.0 : max(0.0, l.depth - uintBitsToFloat(k) - frame.shadow.y);
      float tap = exp(-below * frame.shadow.x);
      vis += tap * (dx == 0 ? 1.0 - w.x : w.x) * (dy == 0 ? 1.0 - w.y : w.y);
    }
  return vis;
}

vec3 view_to_eye(vec3 p) {
  return frame.cam_eye.w > 0.5 ? -frame.cam_forward.xyz : normalize(frame.cam_eye.xyz - p);
}

float lobe(vec3 T, vec3 N, float shift, vec3 H, float exponent) {
  vec3 t = normalize(T + shift * N);
  float th = dot(t, H);
  return pow(sqrt(max(0.0, 1.0 - th * th)), exponent);
}

vec3 light_fibre(vec3 p, vec3 T, vec3 N, vec3 V, vec3 base, vec3 light_pos, vec3 light_color) {
  vec3 L = normalize(light_pos - p);
  float tl = dot(T, L);
  float facing = clamp(dot(N, L) * 0.5 + 0.5, 0.0, 1.0);
  vec3 diffuse = base * (frame.hair_params.z * sqrt(max(0.0, 1.0 - tl * tl)) * mix(0.3, 1.0, facing));
  vec3 H = normalize(L + V);
  float front = smoothstep(-0.2, 0.4, dot(N, L));
  vec3 spec = frame.spec1.rgb * lobe(T, N, frame.hair_params.x, H, frame.spec1.a) +
              frame.spec2.rgb * base * lobe(T, N, frame.hair_params.y, H, frame.spec2.a);
  return light_color * (diffuse + front * spec);
}

uint hash_u32(uint x) {
  x ^= x >> 16; x *= 0x7feb352du;
  x ^= x >> 15; x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  uint n_points = frame.counts.x;
  if (i >= n_points + frame.counts.y) return;
  if (i < n_points) {
    vec4 a = points[i];
    uint meta = floatBitsToUint(a.w);
    vec3 prev = (meta & kFirst) != 0u ? a.xyz : points[i - 1u].xyz;
    vec3 next = (meta & kLast) != 0u ? a.xyz : points[i + 1u].xyz;
    vec3 T = next - prev;
    T = dot(T, T) > 1e-20 ? normalize(T) : vec3(0.0, -1.0, 0.0);
    vec3 V = view_to_eye(a.xyz);
    vec3 N = V - dot(V, T) * T;
    N = dot(N, N) > 1e-12 ? normalize(N) : V;
    vec3 base = frame.hair_color.rgb;
    if (frame.counts.w != 0u) {
      vec4 c = unpackUnorm4x8(point_colors[i]);
      base = vec3(srgb_decode(c.r), srgb_decode(c.g), srgb_decode(c.b));
    }
    float h = float(hash_u32(meta & kStrandMask) & 0xffffu) / 65535.0;
    base *= 1.0 + frame.hair_color.a * (2.0 * h - 1.0);
    vec3 c = frame.ambient.rgb * base +
             key_visibility(a.xyz) * light_fibre(a.xyz, T, N, V, base, frame.key_pos.xyz, frame.key_color.rgb) +
             light_fibre(a.xyz, T, N, V, base, frame.fill_pos.xyz, frame.fill_color.rgb);
    colors[i] = encode_color(c);
  } else {
    uint v = i - n_points;
    vec3 p = head_vertices[2u * v].xyz, n = head_vertices[2u * v + 1u].xyz;
    vec3 V = view_to_eye(p);
    if (dot(n, V) < 0.0) n = -n;  // both sides are drawn
    vec3 base = frame.skin.rgb;
    vec3 Lk = normalize(frame.key_pos.xyz - p), Lf = normalize(frame.fill_pos.xyz - p);
    vec3 c = frame.ambient.rgb * base +
             key_visibility(p) * frame.key_color.rgb * base * max(dot(n, Lk), 0.0) +
             frame.fill_color.rgb * base * max(dot(n, Lf), 0.0);
    colors[i] = encode_color(c);
  }
}
