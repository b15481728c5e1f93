#version 460
// Indirect dispatch arguments from the counters, clamped to capacity: the
// triangles the fast pass deferred, the tiles, the culling candidates and
// each level's splat. The consumers stride over their items, so the group
// counts are capped without losing any.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"

layout(local_size_x = 1) in;
layout(set = 0, binding = 0, std430) readonly buffer Params { VirParams params; };
layout(set = 0, binding = 1, std430) buffer Counters { uint counters[]; };

uint groups(uint items, uint group_size) {
  return clamp((items + group_size - 1u) / group_size, 1u, uint(PENUMBRA_MAX_DISPATCH_GROUPS));
}

void write_args(uint at, uint group_count) {
  counters[at] = group_count;
  counters[at + 1u] = 1u;
  counters[at + 2u] = 1u;
}

void main() {
  write_args(PENUMBRA_COUNTER_TILE_DISPATCH, groups(min(counters[PENUMBRA_COUNTER_TILES], uint(params.culling.z)), 1u));
  write_args(PENUMBRA_COUNTER_DEFERRED_DISPATCH,
             groups(min(counters[PENUMBRA_COUNTER_DEFERRED], uint(params.deferral.x)), PENUMBRA_VIR_GROUP_SIZE));
  write_args(PENUMBRA_COUNTER_DISPATCH,
             groups(min(counters[PENUMBRA_COUNTER_CANDIDATES], uint(params.capacity.y)), PENUMBRA_VIR_GROUP_SIZE));
  for (uint level = 0u; level < PENUMBRA_MAX_POINT_LEVELS; ++level) {
    uint points = min(counters[PENUMBRA_COUNTER_APPENDED + level], uint(params.capacity.x));
    write_args(PENUMBRA_COUNTER_SPLAT_DISPATCH + 4u * level, groups(points, PENUMBRA_SPLAT_GROUP_SIZE));
    counters[PENUMBRA_COUNTER_SPLAT_DISPATCH + 4u * level + 3u] = points;  // for the splat's bounds
    counters[PENUMBRA_COUNTER_DRAW + 4u * level] = points;
    counters[PENUMBRA_COUNTER_DRAW + 4u * level + 1u] = 1u;
    counters[PENUMBRA_COUNTER_DRAW + 4u * level + 2u] = 0u;
    counters[PENUMBRA_COUNTER_DRAW + 4u * level + 3u] = 0u;
  }
}
