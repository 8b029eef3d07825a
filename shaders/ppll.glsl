// The per-pixel linked list: a head pointer per pixel (r32ui image, 0xffffffff = empty), a pool
// of nodes and the counter that allocates them. The counter keeps counting past the capacity so
// the host learns how many nodes the frame needed.
#ifndef COIF_PPLL_GLSL
#define COIF_PPLL_GLSL

const uint kNull = 0xffffffffu;

struct Node {
  float depth;  // window depth in [0,1]
  uint id;      // global index of the segment's first point: strand-major, so (strand, segment)
  uint next;    // next node of the pixel, or kNull
  uint rg;      // packHalf2x16(shaded colour r, g)
  uint ba;      // packHalf2x16(shaded colour b, alpha)
};

layout(std430, set = 0, binding = 4) buffer Nodes { Node nodes[]; };
layout(std430, set = 0, binding = 5) buffer Counter { uint node_count; };
layout(set = 0, binding = 6, r32ui) uniform coherent uimage2D heads;

#endif
