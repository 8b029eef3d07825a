#version 450
// Hair ribbons seen by the view camera (frame.cam[1]): see hair_ribbon.glsl.
#extension GL_GOOGLE_include_directive : require
#include "hair_ribbon.glsl"
