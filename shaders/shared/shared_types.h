// Struct layouts shared by C++ and GLSL. Include this from both sides so a
// field added here cannot drift between the CPU writer and the GPU reader.
// Only mat4, vec4 and uvec4 members: their std140/std430 and C++ (glm)
// layouts agree without padding rules to remember. Counts and indices are
// uvec4s, not floats.
#ifndef PENUMBRA_SHARED_TYPES_H
#define PENUMBRA_SHARED_TYPES_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace penumbra::shader {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
#define PENUMBRA_STRUCT(name) struct name
#else
#define PENUMBRA_STRUCT(name) struct name
#endif

// Per-frame values, one uniform buffer per frame in flight.
PENUMBRA_STRUCT(FrameUniforms) {
  mat4 camera_view_proj;
  mat4 light_view_proj;   // the hard shadow map's view-projection
  vec4 light_direction;   // xyz: direction towards the light (normalized), w: unused
  vec4 light_color;       // rgb: colour times intensity, a: ambient fraction
  vec4 camera_position;   // xyz, w: unused
  vec4 shadow_params;     // x: 1/resolution, y: constant depth bias, z: normal offset (world units), w: unused
};

// Per-draw push constants shared by the depth, shadow and shading pipelines;
// 96 bytes, inside the 128 bytes every Vulkan device guarantees.
PENUMBRA_STRUCT(DrawPushConstants) {
  mat4 model;
  vec4 base_color;
  uvec4 draw_params;  // x: which view-projection of FrameUniforms (0 camera, 1 light), y: the shadow view
};

#ifdef __cplusplus
static_assert(sizeof(FrameUniforms) == 192, "FrameUniforms: two mat4 and four vec4");
static_assert(sizeof(DrawPushConstants) == 96, "DrawPushConstants must fit the guaranteed 128 bytes");
}  // namespace penumbra::shader
#endif

// Vertex layout of static meshes: position then normal, 24 bytes.
#define PENUMBRA_VERTEX_STRIDE 24

#endif
