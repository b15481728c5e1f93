#version 460
#extension GL_GOOGLE_include_directive : require
#define SHADOWS 0
#include "shade_common.glsl"
