#version 460
// VIR's resolve over the points' maps and the hybrid's raster depth maps
// (resolve_vir.glsl; VirSettings::raster_depth_maps).
#define PENUMBRA_RASTER_DEPTH
#extension GL_GOOGLE_include_directive : require
#include "resolve_vir.glsl"
