// The preview pass (issue 15 item 3, src/render/preview_renderer.cpp): strands as 1-pixel lines
// and the head as triangles, rasterized in compute into one 32-bit key per pixel,
//   key = quantized depth << id_bits | id   (id: point index of a segment's first point for
//                                            hair, #points + triangle index for the head),
// so one atomicMin keeps the nearest fragment, ties broken by id (deterministic images), and a
// resolve pass shades the winner. Every pipeline binds the same buffers.
#ifndef COIF_PREVIEW_COMMON_GLSL
#define COIF_PREVIEW_COMMON_GLSL

struct PreviewFrame {
  mat4 cam_vp;        // world -> clip of the view camera (Vulkan: y down, depth 0..1)
  vec4 cam_depth;     // dot(cam_depth, vec4(p, 1)): depth in [0, 1] from near to far
  vec4 cam_eye;       // xyz eye; w 1 for orthographic (view direction -cam_forward)
  vec4 cam_forward;   // xyz unit view direction
  mat4 light_vp;      // world -> clip of the key light's orthographic camera
  vec4 light_depth;   // as cam_depth for the light, over 2 * radius
  vec4 key_pos, key_color, fill_pos, fill_color, ambient;
  vec4 hair_color;    // rgb linear base colour, a per-strand brightness variation
  vec4 spec1, spec2;  // rgb lobe colour, a exponent
  vec4 hair_params;   // x primary shift, y secondary shift, z diffuse weight, w exposure
  vec4 skin;          // rgb linear skin colour, w 1 when the head is a holdout
  vec4 shadow;        // x optical depth per unit of light depth, y bias (light depth), z on, w tonemap
  uvec4 sizes;        // x width, y height, z shadow map size, w id_bits
  uvec4 counts;       // x points, y head vertices, z head triangles, w 1 when points have colours
  uvec4 extra;        // x background (packed sRGB RGBA8), y depth levels - 1
};

layout(std430, set = 0, binding = 0) readonly buffer Frame { PreviewFrame frame; };
// xyz position (cm); w the bits of strand index | kFirst | kLast.
layout(std430, set = 0, binding = 1) readonly buffer Points { vec4 points[]; };
// Per-point colour (packed sRGB RGBA8), one dummy entry when the strands have none.
layout(std430, set = 0, binding = 2) readonly buffer PointColors { uint point_colors[]; };
// Per head vertex: position (xyz, cm) then unit normal (xyz).
layout(std430, set = 0, binding = 3) readonly buffer HeadVertices { vec4 head_vertices[]; };
layout(std430, set = 0, binding = 4) readonly buffer HeadIndices { uint head_indices[]; };
// Light depth (float bits) of the nearest hair or head from the key light, per shadow texel.
layout(std430, set = 0, binding = 5) buffer ShadowKeys { uint shadow_keys[]; };
// The view's key per pixel (see above); 0xffffffff: nothing.
layout(std430, set = 0, binding = 6) buffer Keys { uint keys[]; };
// Per hair point, then per head vertex, as the view sees it this frame: xy pixel coordinates
// (centres at +0.5), z depth in [0, 1] (-1: behind the eye), w the bits of its shaded colour
// (packed sRGB RGBA8).
layout(std430, set = 0, binding = 7) buffer Screen { vec4 screen[]; };
// The image, packed sRGB RGBA8 per pixel, rows top to bottom.
layout(std430, set = 0, binding = 8) writeonly buffer Out { uint out_pixels[]; };
// shadow_keys' minimum over each texel's 3x3 neighbourhood: a 1-texel line leaves gaps between
// fibres sparser than a texel, and the light would leak through them.
layout(std430, set = 0, binding = 9) buffer ShadowNear { uint shadow_near[]; };
// The key light's visibility per hair point, then per head vertex: it depends on the hair and
// the light but not on the camera, so it is computed once per scene and light, not per frame.
layout(std430, set = 0, binding = 10) buffer Visibility { float visibility[]; };

const uint kFirst = 0x40000000u;
const uint kLast = 0x80000000u;
const uint kStrandMask = 0x3fffffffu;
const uint kEmpty = 0xffffffffu;

// mode 0: the key light's shadow map; 1: the view.
struct Projected {
  vec2 px;      // pixel coordinates (pixel centres at +0.5)
  float depth;  // [0, 1] (clamped)
  bool valid;   // in front of the eye
};

Projected project(uint mode, vec3 p) {
  Projected r;
  vec4 c = mode == 0u ? frame.light_vp * vec4(p, 1.0) : frame.cam_vp * vec4(p, 1.0);
  float size_x = mode == 0u ? float(frame.sizes.z) : float(frame.sizes.x);
  float size_y = mode == 0u ? float(frame.sizes.z) : float(frame.sizes.y);
  r.valid = c.w > 1e-6;
  vec2 ndc = c.xy / max(c.w, 1e-6);
  r.px = (ndc * 0.5 + 0.5) * vec2(size_x, size_y);
  float d = dot(mode == 0u ? frame.light_depth : frame.cam_depth, vec4(p, 1.0));
  r.depth = clamp(d, 0.0, 1.0);
  return r;
}

// The raster shaders are compiled twice (preview_*_light.comp, preview_*_view.comp) with
// PREVIEW_LIGHT 1 or 0, so their inner loops have no branch on the pass.
#ifdef PREVIEW_LIGHT
#if PREVIEW_LIGHT
uint make_key(float depth, uint id) { return floatBitsToUint(depth); }
// A plain read first: most fragments are behind what the pixel holds, and a read costs far
// less than a locked read-modify-write on a CPU device. A stale read only costs an atomic.
void write_key(ivec2 px, uint key) {
  uint i = uint(px.y) * frame.sizes.z + uint(px.x);
  if (shadow_keys[i] > key) atomicMin(shadow_keys[i], key);
}
vec2 raster_size() { return vec2(frame.sizes.z); }
#else
uint make_key(float depth, uint id) {
  return (uint(depth * float(frame.extra.y) + 0.5) << frame.sizes.w) | id;
}
void write_key(ivec2 px, uint key) {
  uint i = uint(px.y) * frame.sizes.x + uint(px.x);
  if (keys[i] > key) atomicMin(keys[i], key);
}
vec2 raster_size() { return vec2(frame.sizes.xy); }
#endif
#endif

uint pack_color(vec3 srgb, float a) { return packUnorm4x8(vec4(clamp(srgb, 0.0, 1.0), a)); }

float srgb_decode(float v) {
  return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
}

// The sRGB curve from square roots (Ian Taylor's fit, within 0.4% of it above 1/255): a pow
// per channel and point was a fifth of the shading pass on lavapipe.
vec3 srgb_encode_fast(vec3 v) {
  v = clamp(v, 0.0, 1.0);
  vec3 s1 = sqrt(v), s2 = sqrt(s1), s3 = sqrt(s2);
  return clamp(0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3, 0.0, 1.0);
}

// Linear colour to the image's packed sRGB (exposure, optional ACES, encoding).
uint encode_color(vec3 linear) {
  vec3 v = max(linear * frame.hair_params.w, vec3(0.0));
  if (frame.shadow.w > 0.5) v = clamp((v * (2.51 * v + 0.03)) / (v * (2.43 * v + 0.59) + 0.14), 0.0, 1.0);
  return pack_color(srgb_encode_fast(v), 1.0);
}

#endif
