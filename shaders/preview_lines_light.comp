#version 450
// The light pass of shaders/preview_lines.glsl.
#define PREVIEW_LIGHT 1
#include "preview_lines.glsl"
