#version 450
// The head: Lambert from the key light (shadowed by the head itself and by the hair, through
// the same deep-shadow lookup as the fibres) and the fill light, plus ambient, in skin colour.
#extension GL_GOOGLE_include_directive : require
#include "hair_common.glsl"
#include "shadow_lookup.glsl"

layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 out_color;

void main() {
  vec3 N = normalize(v_normal);
  vec3 V = view_dir(frame.cam[1], v_world);
  if (dot(N, V) < 0.0) N = -N;  // back faces of open meshes: shade the side we see
  vec3 Lk = normalize(frame.key_pos.xyz - v_world);
  vec3 Lf = normalize(frame.fill_pos.xyz - v_world);
  float nk = max(dot(N, Lk), 0.0);
  // The head-map bias grows at grazing light, where one texel spans more depth.
  float slope = sqrt(max(0.0, 1.0 - nk * nk)) / max(nk, 0.2);
  float vis = nk > 0.0 ? key_light_visibility(v_world, frame.shadow_params.x * slope) : 0.0;
  vec3 skin = frame.skin.rgb;
  vec3 c = frame.ambient.rgb * skin + frame.key_color.rgb * skin * nk * vis +
           frame.fill_color.rgb * skin * max(dot(N, Lf), 0.0);
  // A holdout head hides the hair behind it but leaves the background (a photo) showing.
  out_color = frame.skin.a > 0.5 ? vec4(0.0) : vec4(c, 1.0);
}
