#version 460
// Between two levels of vir_split.comp: the dispatch over the queue just
// filled (clamped to capacity; zero groups when nothing was split), the most
// parts any level asked for (for the queues' growth), and the other queue
// emptied for the next level's parts.
#extension GL_GOOGLE_include_directive : require
#include "shared/point_types.h"

layout(local_size_x = 1) in;
layout(set = 0, binding = 0, std430) readonly buffer Params { VirParams params; };
layout(set = 0, binding = 1, std430) buffer Counters { uint counters[]; };
layout(push_constant, std430) uniform Push {
  uint depth;  // unused here
  uint queue;  // the queue the next vir_split.comp reads
} push;

void main() {
  uint asked = counters[PENUMBRA_COUNTER_QUEUE + push.queue];
  counters[PENUMBRA_COUNTER_PIECES] = max(counters[PENUMBRA_COUNTER_PIECES], asked);
  uint parts = min(asked, uint(params.view_right.w));
  counters[PENUMBRA_COUNTER_SPLIT_DISPATCH] =
      min((parts + PENUMBRA_VIR_GROUP_SIZE - 1u) / PENUMBRA_VIR_GROUP_SIZE, uint(PENUMBRA_MAX_DISPATCH_GROUPS));
  counters[PENUMBRA_COUNTER_SPLIT_DISPATCH + 1u] = 1u;
  counters[PENUMBRA_COUNTER_SPLIT_DISPATCH + 2u] = 1u;
  counters[PENUMBRA_COUNTER_QUEUE + 1u - push.queue] = 0u;
}
