// The GPU skinning pass's push constants, shared by C++ and GLSL.
#ifndef PENUMBRA_SKINNING_TYPES_H
#define PENUMBRA_SKINNING_TYPES_H

#ifdef __cplusplus
#include <cstdint>
namespace penumbra::shader {
using uint = uint32_t;
#endif

// Buffer layouts (std430, plain scalar arrays so C++ and GLSL agree without padding):
//   bind_vertices   float[6 * vertex_count]    position xyz, normal xyz (the render Vertex layout)
//   joints          uint[4 * vertex_count]     8 joint indices, two 16-bit values per uint (low first)
//   weights         float[8 * vertex_count]    8 weights, unused ones 0
//   palette         mat4[joint_count]          world(joint) * inverse_bind(joint)
//   morph_deltas    float[6 * vertex_count * target_count]  per target: position xyz, normal xyz deltas
//   morph_weights   float[target_count]
//   skinned         float[6 * vertex_count]    output, same layout as bind_vertices
struct SkinningPushConstants {
  uint vertex_count;
  uint influence_count;  // 0, 4 or 8
  uint target_count;
  uint joint_count;
};

#ifdef __cplusplus
static_assert(sizeof(SkinningPushConstants) == 16, "SkinningPushConstants layout");
}  // namespace penumbra::shader
#endif

#define PENUMBRA_SKINNING_GROUP_SIZE 64

#endif
