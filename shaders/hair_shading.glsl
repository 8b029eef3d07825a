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

// Marschner-style lobes as fitted by Karis ("Physically Based Hair Shading in Unreal", 2016):
// each lobe p in {R, TT, TRT} is M_p (a Gaussian in the longitudinal half angle, shifted by the
// cuticle tilt) times N_p (azimuthal: Fresnel, absorption by the fibre through the hair colour,
// and a fitted distribution in the azimuth phi between light and view). No cosine factor: the
// lobes are the scattering function times it, as in the paper.
float hair_gaussian(float b, float x) {
  return exp(-0.5 * x * x / (b * b)) / (2.50662827 * b);
}
float hair_fresnel(float cos_theta) {
  const float f0 = 0.04652;  // eta = 1.55 (keratin)
  float m = 1.0 - cos_theta;
  return f0 + (1.0 - f0) * m * m * m * m * m;
}
vec3 marschner_lobes(vec3 T, vec3 V, vec3 L, vec3 base) {
  float r = clamp(frame.model.z, 0.05, 1.0);
  float shift = frame.model.w;
  float sin_l = clamp(dot(L, T), -1.0, 1.0), sin_v = clamp(dot(V, T), -1.0, 1.0);
  float cos_d = max(cos(0.5 * abs(asin(sin_v) - asin(sin_l))), 1e-3);
  vec3 lp = L - sin_l * T, vp = V - sin_v * T;
  float cos_phi = dot(lp, vp) * inversesqrt(max(dot(lp, lp) * dot(vp, vp), 1e-8));
  cos_phi = clamp(cos_phi, -1.0, 1.0);
  float cos_half_phi = sqrt(clamp(0.5 + 0.5 * cos_phi, 0.0, 1.0));
  float b_r = r * r, b_tt = 0.5 * r * r, b_trt = 2.0 * r * r;
  float x = sin_l + sin_v;
  vec3 base_c = clamp(base, vec3(1e-3), vec3(1.0));
  // R: reflection at the cuticle, uncoloured, toward the root.
  float m_r = hair_gaussian(b_r * 1.41421356 * max(cos_half_phi, 0.05), x + 2.0 * shift);
  float n_r = 0.25 * cos_half_phi * hair_fresnel(sqrt(clamp(0.5 + 0.5 * dot(L, V), 0.0, 1.0)));
  // TT: through the fibre, strong when it is lit from behind.
  float m_tt = hair_gaussian(b_tt, x - shift);
  float a = 1.0 / (1.19 / cos_d + 0.36 * cos_d);
  float h = cos_half_phi * (1.0 + a * (0.6 - 0.8 * cos_phi));
  float f_tt = hair_fresnel(cos_d * sqrt(clamp(1.0 - h * h, 0.0, 1.0)));
  vec3 t_tt = pow(base_c, vec3(0.5 * sqrt(clamp(1.0 - h * h * a * a, 0.0, 1.0)) / cos_d));
  float n_tt = exp(-3.65 * cos_phi - 3.98);
  // TRT: in, reflected at the back, out: the tinted second highlight toward the tip.
  float m_trt = hair_gaussian(b_trt, x - 4.0 * shift);
  float f_trt = hair_fresnel(0.5 * cos_d);
  vec3 t_trt = pow(base_c, vec3(0.8 / cos_d));
  float n_trt = exp(17.0 * cos_phi - 16.78);
  return frame.spec1.rgb / 0.30 * (m_r * n_r) +
         vec3(m_tt * n_tt * (1.0 - f_tt) * (1.0 - f_tt)) * t_tt +
         vec3(m_trt * n_trt * (1.0 - f_trt) * (1.0 - f_trt) * f_trt) * t_trt * (frame.spec2.rgb / 0.8);
}

vec3 light_hair_marschner(vec3 p, vec3 T, vec3 N, vec3 V, vec3 base, vec3 light_pos,
                          vec3 light_color) {
  vec3 L = normalize(light_pos - p);
  float tl = dot(T, L);
  float sin_tl = sqrt(max(0.0, 1.0 - tl * tl));
  float facing = clamp(dot(N, L) * 0.5 + 0.5, 0.0, 1.0);
  vec3 diffuse = base * (frame.hair_params.z * sin_tl * mix(0.3, 1.0, facing));
  return light_color * (diffuse + marschner_lobes(T, V, L, base));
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
  if (frame.model.y > 0.5) {
    c += vis * light_hair_marschner(p, T, N, V, base, frame.key_pos.xyz, frame.key_color.rgb);
    c += light_hair_marschner(p, T, N, V, base, frame.fill_pos.xyz, frame.fill_color.rgb);
  } else {
    c += vis * light_hair(p, T, N, V, base, frame.key_pos.xyz, frame.key_color.rgb);
    c += light_hair(p, T, N, V, base, frame.fill_pos.xyz, frame.fill_color.rgb);
  }
  return c;
}

#endif
