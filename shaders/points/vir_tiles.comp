#version 460
// The big triangles' samples: one workgroup per 16 x 16 tile of a triangle's
// level-0 grid or of its part of the light-plane lattice (vir_generate.comp wrote the records and tiles); workgroups
// stride over the tiles, whose count comes from the counters.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"
#include "vir_lattice.glsl"

layout(local_size_x = PENUMBRA_TILE_SIZE, local_size_y = PENUMBRA_TILE_SIZE) in;

void main() {
  uint tile_count = min(counters[PENUMBRA_COUNTER_TILES], uint(params.culling.z));
  uint record_capacity = uint(params.capacity.z);
  for (uint tile = gl_WorkGroupID.x; tile < tile_count; tile += gl_NumWorkGroups.x) {
    uvec2 entry = tiles[tile];
    if (entry.x >= record_capacity) continue;
    uint at = entry.x * PENUMBRA_RECORD_VEC4S;
    uvec4 r0 = records[at], r1 = records[at + 1u], r2 = records[at + 2u];
    vec4 shape = uintBitsToFloat(records[at + 3u]);
    vec2 h0 = uintBitsToFloat(records[at + 4u].xy);
    uint nu = r0.w, nv = r1.w;
    uint tiles_u = (nu + PENUMBRA_TILE_SIZE) / PENUMBRA_TILE_SIZE;
    uint i = (entry.y % tiles_u) * PENUMBRA_TILE_SIZE + gl_LocalInvocationID.x;
    uint j = (entry.y / tiles_u) * PENUMBRA_TILE_SIZE + gl_LocalInvocationID.y;
    if (i > nu || j > nv) continue;
    if ((r2.w & 0x8000u) != 0u) {  // a triangle on the light-plane lattice (vir_split.glsl, sample_on_lattice)
      vec3 p[3] = vec3[3](uintBitsToFloat(r0.xyz), uintBitsToFloat(r1.xyz), uintBitsToFloat(r2.xyz));
      LatticeTriangle lt = lattice_triangle(p, int(r2.w >> 16) - 32768);
      uvec4 r3 = records[at + 3u];
      lattice_sample(lt, int(r3.x) + int(i), int(r3.y) + int(j), r2.w & 0x3FFFu);
      continue;
    }
    process_sample(uintBitsToFloat(r0.xyz), uintBitsToFloat(r1.xyz), uintBitsToFloat(r2.xyz), shape.xy, shape.zw, h0,
                   i, j, r2.w & 0xFFFFu, r2.w >> 16);
  }
}
