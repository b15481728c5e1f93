#version 460
// The compute splat into a storage buffer instead of the r32ui image array
// (VirSettings::splat_buffer): the same body (vir_splat_main.glsl), the maps
// layer-major and tightly packed, depth[(layer * R + y) * R + x] over all the
// chunks: the layout vkCmdCopyBufferToImage reads, so one copy turns them into
// the image array the resolve and the raster meshes use. The A/B of the two layouts:
// docs/BENCHMARKS.md, "The shape-dense 2 M scene, 128 views, and the splat
// layout" (the image array won on lavapipe).
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"

layout(push_constant, std430) uniform Push { SplatPush push; };

// Bindings 3..10 are PENUMBRA_SPLAT_BUFFER_CHUNKS ranges of source.w whole
// layers each (one range may not exceed maxStorageBufferRange). Separate
// bindings, not one array binding: pushed as elements of one array, the
// ranges lost every write past the first layer on lavapipe (Mesa 22.3.6).
layout(set = 0, binding = 3, std430) coherent buffer Maps0 { uint depth[]; } maps0;
layout(set = 0, binding = 4, std430) coherent buffer Maps1 { uint depth[]; } maps1;
layout(set = 0, binding = 5, std430) coherent buffer Maps2 { uint depth[]; } maps2;
layout(set = 0, binding = 6, std430) coherent buffer Maps3 { uint depth[]; } maps3;
layout(set = 0, binding = 7, std430) coherent buffer Maps4 { uint depth[]; } maps4;
layout(set = 0, binding = 8, std430) coherent buffer Maps5 { uint depth[]; } maps5;
layout(set = 0, binding = 9, std430) coherent buffer Maps6 { uint depth[]; } maps6;
layout(set = 0, binding = 10, std430) coherent buffer Maps7 { uint depth[]; } maps7;
#if PENUMBRA_SPLAT_BUFFER_CHUNKS != 8
#error "one binding per chunk above"
#endif

// The view loop's layer is the same in every invocation, so the switch does not diverge.
#define MAP_SWITCH(chunk, OP) \
  switch (chunk) { \
    case 0u: OP(maps0); break; case 1u: OP(maps1); break; case 2u: OP(maps2); break; case 3u: OP(maps3); break; \
    case 4u: OP(maps4); break; case 5u: OP(maps5); break; case 6u: OP(maps6); break; default: OP(maps7); break; \
  }

uint map_index(ivec3 texel, uint r) { return ((uint(texel.z) % push.source.w) * r + uint(texel.y)) * r + uint(texel.x); }

uint map_load(ivec3 texel) {
  uint i = map_index(texel, push.views.z), value = 0u;
#define MAP_READ(block) value = block.depth[i]
  MAP_SWITCH(uint(texel.z) / push.source.w, MAP_READ)
  return value;
}

void map_min(ivec3 texel, uint bits) {
  uint i = map_index(texel, push.views.z);
#define MAP_ATOMIC_MIN(block) atomicMin(block.depth[i], bits)
  MAP_SWITCH(uint(texel.z) / push.source.w, MAP_ATOMIC_MIN)
}
#define MAP_LOAD(texel) map_load(texel)
#define MAP_MIN(texel, bits) map_min(texel, bits)

#include "vir_splat_main.glsl"
