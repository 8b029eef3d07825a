// The per-pixel linked list: a head pointer per pixel (r32ui image, 0xffffffff = empty), a pool
// of nodes and the counter that allocates them. The counter keeps counting past the capacity so
// the host learns how many nodes the frame needed.
#ifndef COIF_PPLL_GLSL
#define COIF_PPLL_GLSL
#include "coif/render/hair_bindings.h"

const uint kNull = 0xffffffffu;

struct Node {
  float depth;  // window depth in [0,1]
  uint id;      // global index of the segment's first point: strand-major, so (strand, segment)
  uint next;    // next node of the pixel, or kNull
  uint rg;      // packHalf2x16(shaded colour r, g)
  uint ba;      // packHalf2x16(shaded colour b, alpha)
};

layout(std430, set = 0, binding = COIF_BINDING_NODES) buffer Nodes { Node nodes[]; };
layout(std430, set = 0, binding = COIF_BINDING_COUNTER) buffer Counter { uint node_count; };
layout(set = 0, binding = COIF_BINDING_HEADS, r32ui) uniform coherent uimage2D heads;

#endif
