#pragma once
// Scene components of the first frame. Plain structs, stored densely by the
// ECS; systems in render/systems.h transform them.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/mesh_shapes.h"
#include "shared/shared_types.h"

namespace penumbra::render {

struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
};

struct WorldMatrix {
  glm::mat4 value{1.0f};
};

// Which of the renderer's meshes to draw, and in what colour.
struct MeshInstance {
  uint32_t mesh = 0;
  glm::vec4 base_color{0.8f, 0.8f, 0.8f, 1.0f};
  Bounds local_bounds;  // of the mesh, for fitting the shadow map to the scene
};

// Turns the entity about `axis` at a constant rate (the built-in scene's motion).
struct Spin {
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  float radians_per_second = 0.5f;
};

struct Camera {
  glm::vec3 position{6.0f, 5.0f, 8.0f};
  glm::vec3 target{0.0f, 0.5f, 0.0f};
  float vertical_fov_radians = 0.87f;  // about 50 degrees
  float near_plane = 0.1f;
  float far_plane = 100.0f;
  float aspect = 16.0f / 9.0f;
};

// A hard-shadow light for the first frame (area lights come with the shadow techniques).
struct DirectionalLight {
  glm::vec3 direction_to_light{-0.45f, 1.0f, -0.35f};
  glm::vec3 color{1.0f, 0.97f, 0.9f};
  float ambient = 0.18f;
  bool casts_shadow = true;
  uint32_t shadow_resolution = 1024;
  float depth_bias = 0.0015f;  // in NDC depth, subtracted from the reference
  float normal_offset = 0.03f;  // world units along the receiver normal
};

// One draw of the frame, in world space.
struct DrawItem {
  uint32_t mesh = 0;                // index range in the renderer's tables
  int32_t skinned_vertices = -1;    // GpuSkinning mesh whose output holds the vertices; -1: the static buffer
  glm::mat4 model{1.0f};
  glm::vec4 base_color{1.0f};
  Bounds world_bounds;
};

// What the Extract phase hands to the Render phase: everything the GPU
// passes need, packed, so rendering reads no other component. Lives on the
// frame's singleton entity.
struct FramePacket {
  std::vector<DrawItem> draws;
  shader::FrameUniforms uniforms{};
  bool shadows = false;
  uint32_t shadow_resolution = 1024;
  Bounds scene_bounds;
};

}  // namespace penumbra::render
