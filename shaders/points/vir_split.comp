#version 460
// One level of splitting steep big triangles (vir_split.glsl): one
// invocation per part queued by the level before (vir_generate.comp for the
// first), each split again into the other queue or sampled.
#extension GL_GOOGLE_include_directive : require
#include "vir_common.glsl"
#include "vir_triangle.glsl"
#include "vir_lattice.glsl"
#include "vir_split.glsl"

layout(local_size_x = PENUMBRA_VIR_GROUP_SIZE) in;
layout(push_constant, std430) uniform Push {
  uint depth;  // of the parts read
  uint queue;  // read; the parts of the next level go to 1 - queue
} push;

void main() {
  uint count = min(counters[PENUMBRA_COUNTER_QUEUE + push.queue], piece_capacity());
  uint stride = gl_NumWorkGroups.x * PENUMBRA_VIR_GROUP_SIZE;
  for (uint index = gl_GlobalInvocationID.x; index < count; index += stride)
    process_piece(read_piece(push.queue, index), push.depth, 1u - push.queue);
}
