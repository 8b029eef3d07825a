#version 450
// The view pass of shaders/preview_triangles.glsl.
#define PREVIEW_LIGHT 0
#include "preview_triangles.glsl"
