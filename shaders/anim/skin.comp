#version 460
// GPU skinning: morph targets first, then linear blend skinning with up to 8
// influences, one invocation per vertex. Normals use the inverse-transpose of
// the blended 3x3 and are renormalized, exactly like the CPU twin in
// engine/anim/skinning.cpp, so both agree to float rounding.
#extension GL_GOOGLE_include_directive : require
#include "shared/skinning_types.h"

layout(local_size_x = PENUMBRA_SKINNING_GROUP_SIZE) in;

layout(set = 0, binding = 0, std430) readonly buffer BindVertices { float bind_vertices[]; };
layout(set = 0, binding = 1, std430) readonly buffer Joints { uint joints[]; };
layout(set = 0, binding = 2, std430) readonly buffer Weights { float weights[]; };
layout(set = 0, binding = 3, std430) readonly buffer Palette { mat4 palette[]; };
layout(set = 0, binding = 4, std430) readonly buffer MorphDeltas { float morph_deltas[]; };
layout(set = 0, binding = 5, std430) readonly buffer MorphWeights { float morph_weights[]; };
layout(set = 0, binding = 6, std430) writeonly buffer Skinned { float skinned[]; };

layout(push_constant, std430) uniform Push { SkinningPushConstants params; };

uint joint_index(uint v, uint k) {
  uint packed = joints[v * 4u + k / 2u];
  return (k % 2u == 0u) ? (packed & 0xFFFFu) : (packed >> 16u);
}

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= params.vertex_count) return;
  vec3 position = vec3(bind_vertices[v * 6u + 0u], bind_vertices[v * 6u + 1u], bind_vertices[v * 6u + 2u]);
  vec3 normal = vec3(bind_vertices[v * 6u + 3u], bind_vertices[v * 6u + 4u], bind_vertices[v * 6u + 5u]);

  for (uint t = 0u; t < params.target_count; ++t) {
    float w = morph_weights[t];
    if (w == 0.0) continue;
    uint base = (t * params.vertex_count + v) * 6u;
    position += w * vec3(morph_deltas[base + 0u], morph_deltas[base + 1u], morph_deltas[base + 2u]);
    normal += w * vec3(morph_deltas[base + 3u], morph_deltas[base + 4u], morph_deltas[base + 5u]);
  }

  if (params.influence_count > 0u) {
    mat4 blend = mat4(0.0);
    for (uint k = 0u; k < params.influence_count; ++k) {
      float w = weights[v * 8u + k];
      if (w == 0.0) continue;
      blend += w * palette[min(joint_index(v, k), params.joint_count - 1u)];
    }
    position = (blend * vec4(position, 1.0)).xyz;
    normal = transpose(inverse(mat3(blend))) * normal;
  }
  float len = length(normal);
  if (len > 0.0) normal /= len;

  skinned[v * 6u + 0u] = position.x;
  skinned[v * 6u + 1u] = position.y;
  skinned[v * 6u + 2u] = position.z;
  skinned[v * 6u + 3u] = normal.x;
  skinned[v * 6u + 4u] = normal.y;
  skinned[v * 6u + 5u] = normal.z;
}
