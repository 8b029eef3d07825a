// Kajiya-Kay hair shading with two shifted specular lobes (Scheuermann, "Hair Rendering and
// Shading", GDC 2004): the primary lobe (R, reflection at the cuticle) uses the tangent shifted
// toward the root, the secondary (TRT, light that went through the fibre and back) is shifted
// toward the tip and tinted by the hair colour. T points from root to tip.
#ifndef COIF_HAIR_SHADING_GLSL
#define COIF_HAIR_SHADING_GLSL
#include "hair_common.glsl"

float strand_specular(vec3 T, vec3 N, float shift, vec3 H, float exponent) {
  vec3 t = normalize(T + shift * N);
  float th = dot(t, H);
  return pow(sqrt(max(0.0, 1.0 - th * th)), exponent);
}

vec3 light_hair(vec3 p, vec3 T, vec3 N, vec3 V, vec3 base, vec3 light_pos, vec3 light_color) {
  vec3 L = normalize(light_pos - p);
  float tl = dot(T, L);
  float sin_tl = sqrt(max(0.0, 1.0 - tl * tl));
  // Kajiya-Kay's diffuse has no normal, so it lights fibres from behind as brightly as from the
  // front; darken the side facing away from the light (Scheuermann's wrap).
  float facing = clamp(dot(N, L) * 0.5 + 0.5, 0.0, 1.0);
  vec3 diffuse = base * (frame.hair_params.z * sin_tl * mix(0.3, 1.0, facing));
  vec3 H = normalize(L + V);
  float front = smoothstep(-0.2, 0.4, dot(N, L));
  vec3 spec = frame.spec1.rgb * strand_specular(T, N, frame.hair_params.x, H, frame.spec1.a) +
              frame.spec2.rgb * base * strand_specular(T, N, frame.hair_params.y, H, frame.spec2.a);
  return light_color * (diffuse + front * spec);
}

// Shaded colour of a fibre point p with unit tangent T and base colour `base`, as seen by the
// view camera; `vis` is the key light's visibility (shadows of the head and the hair), the fill
// light is not shadowed.
vec3 shade_hair(vec3 p, vec3 T, vec3 base, float vis) {
  vec3 V = view_dir(frame.cam[1], p);
  // The fibre normal facing the viewer: V without its component along the fibre.
  vec3 N = V - dot(V, T) * T;
  N = dot(N, N) > 1e-12 ? normalize(N) : V;
  vec3 c = frame.ambient.rgb * base;
  c += vis * light_hair(p, T, N, V, base, frame.key_pos.xyz, frame.key_color.rgb);
  c += light_hair(p, T, N, V, base, frame.fill_pos.xyz, frame.fill_color.rgb);
  return c;
}

#endif
