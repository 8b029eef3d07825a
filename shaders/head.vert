#version 450
// The opaque head mesh, seen from frame.cam[camera] (0: key light for the shadow map,
// 1: the view camera).
#extension GL_GOOGLE_include_directive : require
#include "hair_common.glsl"

layout(push_constant) uniform Push { uint camera; } pc;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;

void main() {
  v_world = in_position;
  v_normal = in_normal;
  gl_Position = frame.cam[pc.camera].view_proj * vec4(in_position, 1.0);
}
