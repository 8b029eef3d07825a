#version 450
// The light pass of shaders/preview_triangles.glsl.
#define PREVIEW_LIGHT 1
#include "preview_triangles.glsl"
