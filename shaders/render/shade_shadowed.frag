#version 460
#extension GL_GOOGLE_include_directive : require
#define SHADOWS 1
#include "shade_common.glsl"
