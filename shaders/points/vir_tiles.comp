#version 460
// The big triangles' samples: one workgroup per 16 x 16 tile of a triangle's
// level-0 grid (vir_generate.comp wrote the records and tiles); workgroups
// stride over the tiles, whose count comes from the counters.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"

layout(local_size_x = PENUMBRA_TILE_SIZE, local_size_y = PENUMBRA_TILE_SIZE) in;

void main() {
  uint tile_count = min(counters[PENUMBRA_COUNTER_TILES], uint(params.culling.z));
  uint record_capacity = uint(params.capacity.z);
  for (uint tile = gl_WorkGroupID.x; tile < tile_count; tile += gl_NumWorkGroups.x) {
    uvec2 entry = tiles[tile];
    if (entry.x >= record_capacity) continue;
    uvec4 r0 = records[entry.x * 4u], r1 = records[entry.x * 4u + 1u];
    uvec4 r2 = records[entry.x * 4u + 2u], r3 = records[entry.x * 4u + 3u];
    uint nu = r1.w, nv = r2.w;
    uint tiles_u = (nu + PENUMBRA_TILE_SIZE) / PENUMBRA_TILE_SIZE;
    uint i = (entry.y % tiles_u) * PENUMBRA_TILE_SIZE + gl_LocalInvocationID.x;
    uint j = (entry.y / tiles_u) * PENUMBRA_TILE_SIZE + gl_LocalInvocationID.y;
    if (i > nu || j > nv) continue;
    vec3 shape = uintBitsToFloat(r3.xyz);
    process_sample(uintBitsToFloat(r0.xyz), uintBitsToFloat(r1.xyz), uintBitsToFloat(r2.xyz), shape.x, shape.yz,
                   uintBitsToFloat(r0.w), i, j, r3.w & 0xFFFFu, r3.w >> 16);
  }
}
