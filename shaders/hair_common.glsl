// Shared by every hair-renderer shader: the per-frame constants (mirrors FrameConstants in
// src/render/hair_renderer.cpp, std140) and the strand point buffers.
#ifndef COIF_HAIR_COMMON_GLSL
#define COIF_HAIR_COMMON_GLSL
#include "coif/render/hair_bindings.h"

struct CameraGPU {
  mat4 view_proj;   // world (cm) -> Vulkan clip space (y down, z in [0,1])
  vec4 eye;         // xyz: eye position (cm); w: 1 for an orthographic camera, else 0
  vec4 forward;     // xyz: unit view direction
  vec4 viewport;    // width, height, 1/width, 1/height (pixels)
  vec4 lens;        // x near, y far (cm), z |P[1][1]|, w minimum drawn ribbon width (pixels)
};

layout(std140, set = 0, binding = COIF_BINDING_FRAME) uniform Frame {
  CameraGPU cam[2];    // 0: key light (shadow maps), 1: the view camera
  vec4 key_pos;        // xyz key light position (cm)
  vec4 key_color;      // rgb: colour * intensity
  vec4 fill_pos;
  vec4 fill_color;
  vec4 ambient;        // rgb
  vec4 hair_color;     // rgb base colour (linear), a: opacity of one fibre covering a pixel
  vec4 spec1;          // rgb primary (R) specular colour, a: exponent
  vec4 spec2;          // rgb secondary (TRT) specular colour (tinted by the base), a: exponent
  vec4 hair_params;    // x primary shift, y secondary shift, z diffuse weight, w colour variation
  vec4 skin;           // rgb skin colour of the head mesh; a = 1: the head is a holdout
  vec4 shadow;         // x self-shadow bias (cm), y absorption per fibre, z light depth range (cm), w enabled
  vec4 shadow_params;  // x head depth bias (cm), y head map size, z PCF radius, w opacity map size (texels)
  vec4 model;         // x strand density (fibres per drawn strand), y shading model (0 Kajiya-Kay,
                       // 1 Marschner), z Marschner roughness, w Marschner cuticle shift (radians)
  uvec4 counts;        // x node capacity (ppll) or tile-list capacity (compute), y per-point
                       // colour present, z point count,
                       // w flags (bit 0: hair shaded per point in the vertex shader)
} frame;

// xyz: position (cm), w: radius (cm).
layout(std430, set = 0, binding = COIF_BINDING_POINTS) readonly buffer Points { vec4 points[]; };
// strand index << 2 | (last point) << 1 | (first point).
layout(std430, set = 0, binding = COIF_BINDING_POINT_INFO) readonly buffer PointInfo { uint point_info[]; };
// rgb: per-point colour (linear), used when frame.counts.y != 0.
layout(std430, set = 0, binding = COIF_BINDING_POINT_COLOR) readonly buffer PointColor { vec4 point_color[]; };

// Integer hash (lowbias32) for per-strand variation that is the same on every run.
uint hash_u32(uint x) {
  x ^= x >> 16; x *= 0x7feb352du;
  x ^= x >> 15; x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Unit tangent at point p, root to tip: the central difference of its neighbours (one-sided at
// the root and the tip).
vec3 point_tangent(uint p) {
  uint info = point_info[p];
  vec3 P = points[p].xyz;
  vec3 prev = (info & 1u) != 0u ? P : points[p - 1u].xyz;
  vec3 next = (info & 2u) != 0u ? P : points[p + 1u].xyz;
  vec3 T = next - prev;
  return dot(T, T) > 1e-20 ? normalize(T) : vec3(0.0, -1.0, 0.0);
}

// Base colour of the fibre at point p: its own colour or the hair's, with a per-strand
// brightness variation that breaks up the flat look of identical fibres.
vec3 fibre_base_color(uint p) {
  uint strand = point_info[p] >> 2;
  vec3 base = frame.counts.y != 0u ? point_color[p].rgb : frame.hair_color.rgb;
  float h = float(hash_u32(strand) & 0xffffu) / 65535.0;
  return base * (1.0 + frame.hair_params.w * (2.0 * h - 1.0));
}

vec3 view_dir(CameraGPU c, vec3 p) {
  return c.eye.w > 0.5 ? -c.forward.xyz : normalize(c.eye.xyz - p);
}

#endif
