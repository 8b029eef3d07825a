#version 450
// Hair ribbons seen by the key light (frame.cam[0]) for its depth map: see hair_ribbon.glsl.
#extension GL_GOOGLE_include_directive : require
#define COIF_HAIR_SHADOW_PASS
#include "hair_ribbon.glsl"
