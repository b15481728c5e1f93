#version 460
// VIR's resolve over the points' maps alone (resolve_vir.glsl).
#extension GL_GOOGLE_include_directive : require
#include "resolve_vir.glsl"
