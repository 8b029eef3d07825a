// Descriptor binding numbers of the hair renderer's set 0, included by the C++
// (src/render/hair_renderer*.cpp) and by the GLSL of shaders/ (glslc gets include/ on its
// path), so a buffer cannot be bound to one number and read from another. Plain #defines: the
// one syntax both languages share.
#ifndef COIF_RENDER_HAIR_BINDINGS_H
#define COIF_RENDER_HAIR_BINDINGS_H

#define COIF_BINDING_FRAME 0         // uniform Frame (hair_common.glsl)
#define COIF_BINDING_POINTS 1        // vec4 per strand point: position (cm), radius (cm)
#define COIF_BINDING_POINT_INFO 2    // uint per point: strand << 2 | last << 1 | first
#define COIF_BINDING_POINT_COLOR 3   // vec4 per point: linear rgb (when the strands have colours)
#define COIF_BINDING_NODES 4         // per-pixel linked list nodes (ppll.glsl)
#define COIF_BINDING_COUNTER 5       // the linked list's node counter
#define COIF_BINDING_HEADS 6         // r32ui list heads
#define COIF_BINDING_SHADOW_HEAD 7   // the key light's depth map of the head
#define COIF_BINDING_OPACITY 8       // the key light's deep opacity map of the hair
#define COIF_BINDING_HEAD_COLOR 9    // the opaque head (and background) seen by the camera
#define COIF_BINDING_OUT_COLOR 10    // float rgba per pixel, the resolved frame
#define COIF_BINDING_OUT_AOV 11      // vec2 per pixel: strand direction, coverage
#define COIF_BINDING_PROJECTED 12    // uvec4 per point: window x, y, depth, half width | coverage
#define COIF_BINDING_POINT_SHADE 13  // uvec4 per point: tangent, key visibility, shaded colour
#define COIF_BINDING_TILE_COUNT 14   // uint per screen tile: segments binned to it (then a cursor)
#define COIF_BINDING_TILE_OFFSET 15  // uint per tile + 1: first list entry of each tile, the total
#define COIF_BINDING_TILE_LIST 16    // uint per (tile, segment) pair: the segment's first point
#define COIF_BINDING_HEAD_DEPTH 17   // the head's depth seen by the camera (compute raster)
#define COIF_BINDING_COUNT 18

// Screen tiles of the compute rasteriser and the deep opacity map, pixels per side.
#define COIF_TILE_SIZE 8
// Depth intervals of the deep opacity map (see shaders/opacity_map.glsl).
#define COIF_OPACITY_LAYERS 8

#endif
