#version 460
// Shading with the area light's visibility image (written by the resolve pass).
#extension GL_GOOGLE_include_directive : require
#define SHADOWS 0
#define VISIBILITY_IMAGE 1
#include "shade_common.glsl"
