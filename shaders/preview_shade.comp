#version 450
// Preview pass, every frame: projects every hair point and head vertex into the view and
// shades it (hair: Kajiya-Kay diffuse and two specular lobes from the key light, diffuse from
// the fill light; head: two-sided Lambert), the key light's visibility taken from
// preview_visibility.comp, into `screen`; the raster reads the projection and the resolve
// interpolates the colours along the winning segment or triangle.
layout(local_size_x = 64) in;
#include "preview_common.glsl"

vec3 view_to_eye(vec3 p) {
  return frame.cam_eye.w > 0.5 ? -frame.cam_forward.xyz : normalize(frame.cam_eye.xyz - p);
}

float lobe(vec3 T, vec3 N, float shift, vec3 H, float exponent) {
  vec3 t = normalize(T + shift * N);
  float th = dot(t, H);
  return pow(max(1e-6, 1.0 - th * th), 0.5 * exponent);  // sin^e, without the sqrt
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

// The fill light without its highlights: it is dim, and the lobes' pow is most of the cost.
vec3 fill_fibre(vec3 p, vec3 T, vec3 N, vec3 base) {
  vec3 L = normalize(frame.fill_pos.xyz - p);
  float tl = dot(T, L);
  float facing = clamp(dot(N, L) * 0.5 + 0.5, 0.0, 1.0);
  return frame.fill_color.rgb * base *
         (frame.hair_params.z * sqrt(max(0.0, 1.0 - tl * tl)) * mix(0.3, 1.0, facing));
}

vec4 to_screen(vec3 p, uint color) {
  Projected v = project(1u, p);
  return vec4(v.px, v.valid ? v.depth : -1.0, uintBitsToFloat(color));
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
             visibility[i] * light_fibre(a.xyz, T, N, V, base, frame.key_pos.xyz, frame.key_color.rgb) +
             fill_fibre(a.xyz, T, N, base);
    screen[i] = to_screen(a.xyz, encode_color(c));
  } else {
    uint v = i - n_points;
    vec3 p = head_vertices[2u * v].xyz, n = head_vertices[2u * v + 1u].xyz;
    vec3 V = view_to_eye(p);
    if (dot(n, V) < 0.0) n = -n;  // both sides are drawn
    vec3 base = frame.skin.rgb;
    vec3 Lk = normalize(frame.key_pos.xyz - p), Lf = normalize(frame.fill_pos.xyz - p);
    vec3 c = frame.ambient.rgb * base +
             visibility[i] * frame.key_color.rgb * base * max(dot(n, Lk), 0.0) +
             frame.fill_color.rgb * base * max(dot(n, Lf), 0.0);
    screen[i] = to_screen(p, encode_color(c));
  }
}
