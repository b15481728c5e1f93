#version 460
// Splatting points into depth buffers, compute (the dissertation's method 9
// when one traversal covers all V views; serial and partially parallel runs
// cover one or K views per dispatch). One invocation per point, a loop over
// the traversal's views: nearest texel, depth as float bits (non-negative
// floats order like their bits), a read first to skip hopeless updates (not
// on CPU devices: points/splat_pipelines.h), then an atomic min. Where the perspective footprint (the point's spacing seen by
// the view, from its normal) exceeds one texel, a k x k block is written, so
// points generated for the light's centre still close every texel.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"

layout(push_constant, std430) uniform Push { SplatPush push; };

// The maps as an r32ui image array (VirSettings::splat_buffer off).
layout(set = 0, binding = 3, r32ui) uniform coherent uimage2DArray maps;
#define MAP_LOAD(texel) imageLoad(maps, texel).r
#define MAP_MIN(texel, bits) imageAtomicMin(maps, texel, bits)

#include "vir_splat_main.glsl"
