#version 450
// The view pass of shaders/preview_lines.glsl.
#define PREVIEW_LIGHT 0
#include "preview_lines.glsl"
