#pragma once
// Test scenes with answers that follow from geometry alone: a ground plane
// y = 0 seen from straight above by a camera below the occluder, a square
// occluder at height kOccluderHeight covering x <= 0, and a rectangular
// light at height kLightHeight parallel to the ground.
#include <cmath>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "groundtruth/embree_scene.h"
#include "groundtruth/visibility.h"

namespace penumbra::groundtruth::test_scenes {

inline constexpr float kOccluderHeight = 2.0f;  // h
inline constexpr float kLightHeight = 4.0f;     // H
inline constexpr float kLightWidth = 1.0f;      // w, along x
inline constexpr float kCameraHeight = 1.5f;    // below h, so the camera sees the ground under the edge

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
};

// Horizontal square [x0, x1] x [z0, z1] at height y, two triangles.
inline Mesh horizontal_quad(float x0, float x1, float z0, float z1, float y) {
  return Mesh{{{x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}}, {0, 1, 2, 0, 2, 3}};
}

inline Mesh ground() { return horizontal_quad(-10.0f, 10.0f, -10.0f, 10.0f, 0.0f); }
// Reaches far past everything the camera sees, so its x = 0 edge acts as an
// infinite straight edge parallel to the light's v axis (z).
inline Mesh occluder() { return horizontal_quad(-10.0f, 0.0f, -10.0f, 10.0f, kOccluderHeight); }

inline std::unique_ptr<EmbreeScene> make_scene(bool with_occluder) {
  auto scene = std::make_unique<EmbreeScene>();
  const Mesh g = ground();
  scene->add_mesh(g.positions, g.indices);
  if (with_occluder) {
    const Mesh o = occluder();
    scene->add_mesh(o.positions, o.indices);
  }
  scene->commit();
  return scene;
}

inline RectLight area_light() {
  RectLight light;
  light.center = {0.0f, kLightHeight, 0.0f};
  light.half_width = 0.5f * kLightWidth;
  light.half_height = 0.5f;
  return light;
}

// Straight down from (0, kCameraHeight, 0), 90 degree field of view: the grid
// covers x, z in [-1.5, 1.5] on the ground. Screen right is +x, screen up is -z,
// and Vulkan's y flip puts row 0 at z = -1.5.
inline Camera down_camera(uint32_t width, uint32_t height) {
  Camera camera;
  camera.position = {0.0f, kCameraHeight, 0.0f};
  camera.width = width;
  camera.height = height;
  glm::mat4 projection = glm::perspectiveRH_ZO(glm::radians(90.0f), static_cast<float>(width) / static_cast<float>(height), 0.1f, 50.0f);
  projection[1][1] *= -1.0f;
  camera.view_projection =
      projection * glm::lookAtRH(camera.position, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f));
  return camera;
}

// Visibility of ground point (x, 0, z) under the straight edge, with the shadow
// ray starting at height y0 (the ray offset). The ray to light point (l, H)
// crosses height h at x + (l - x)(h - y0)/(H - y0), unblocked when that is > 0,
// i.e. when l > -x (H - h)/(h - y0). The visible fraction of l in [-w/2, w/2]
// is a linear ramp: clamp(1/2 + x (H - h) / ((h - y0) w), 0, 1), whose width
// on the ground is w (h - y0)/(H - h) (w h/(H - h) for y0 = 0).
inline double edge_visibility(double x, double y0) {
  const double v = 0.5 + x * (kLightHeight - kOccluderHeight) / ((kOccluderHeight - y0) * kLightWidth);
  return std::fmin(1.0, std::fmax(0.0, v));
}

}  // namespace penumbra::groundtruth::test_scenes
