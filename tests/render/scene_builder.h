// Scenes built in code for the GPU tests: every node hangs under one root
// whose TRS is the whole-scene transform (shadow_stress_test's case 9).
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/mesh_shapes.h"
#include "scene/asset.h"

namespace penumbra::render::scene_building {

// Every node hangs under one root whose TRS is the whole-scene
// transform, so camera, light and geometry move and scale together (case 9);
// the builder takes its coordinates in the untransformed frame.

// A mesh of render/mesh_shapes.h as a primitive, moved by `offset`.
inline scene::Primitive primitive_of(const MeshData& mesh, glm::vec3 offset) {
  scene::Primitive p;
  for (const Vertex& v : mesh.vertices) {
    p.positions.push_back(v.position + offset);
    p.normals.push_back(v.normal);
  }
  p.indices = mesh.indices;
  return p;
}

// The rotation whose local -Z (the way lights shine and cameras look) points
// along `direction`.
inline glm::quat facing(glm::vec3 direction) {
  const glm::vec3 d = glm::normalize(direction);
  if (d.y < -0.999f) return glm::angleAxis(glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f));  // straight down
  const glm::vec3 up = std::abs(d.y) > 0.999f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  return glm::quatLookAtRH(d, up);
}

inline const glm::quat kDown = facing(glm::vec3(0.0f, -1.0f, 0.0f));

// A single-sided quad (one primitive, two triangles): corners c -/+ u -/+ v,
// normal along u x v, wound counter-clockwise seen from that side.
inline void append_quad(scene::Primitive& p, glm::vec3 c, glm::vec3 u, glm::vec3 v) {
  const auto base = static_cast<uint32_t>(p.positions.size());
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  for (const glm::vec3& corner : {c - u - v, c + u - v, c + u + v, c - u + v}) {
    p.positions.push_back(corner);
    p.normals.push_back(n);
  }
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) p.indices.push_back(base + i);
}

class SceneBuilder {
 public:
  explicit SceneBuilder(glm::vec3 translation = glm::vec3(0.0f), float scale = 1.0f) : scale_(scale) {
    asset_.source_name = "shadow_stress (in code)";
    scene::Node root;
    root.name = "root";
    root.translation = translation;
    root.scale = glm::vec3(scale);
    asset_.nodes.push_back(root);
    asset_.scene_roots = {0};
  }

  // The floor: a square of half size `half` in the plane y = `y`, facing up.
  SceneBuilder& ground(float half, float y = 0.0f) {
    return quad(glm::vec3(0.0f, y, 0.0f), glm::vec3(half, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, -half));
  }
  SceneBuilder& quad(glm::vec3 c, glm::vec3 u, glm::vec3 v) {
    scene::Primitive p;
    append_quad(p, c, u, v);
    return primitive(std::move(p));
  }
  // A flat square of half size `half` at height y, facing up, made of n x n
  // cells of two triangles each sharing their vertices (an indexed mesh).
  SceneBuilder& grid(float half, uint32_t n, float y = 0.0f) {
    scene::Primitive p;
    for (uint32_t j = 0; j <= n; ++j)
      for (uint32_t i = 0; i <= n; ++i) {
        p.positions.emplace_back(-half + 2.0f * half * static_cast<float>(i) / static_cast<float>(n), y,
                                 half - 2.0f * half * static_cast<float>(j) / static_cast<float>(n));
        p.normals.emplace_back(0.0f, 1.0f, 0.0f);
      }
    for (uint32_t j = 0; j < n; ++j)
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
        for (uint32_t k : {a, b, c, a, c, d}) p.indices.push_back(k);
      }
    return primitive(std::move(p));
  }
  // A closed box, faces pointing out.
  SceneBuilder& box(glm::vec3 c, glm::vec3 half) {
    scene::Primitive p;
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, d = (a + 2) % 3;
      glm::vec3 ea(0.0f), eb(0.0f), ed(0.0f);
      ea[a] = half[a];
      eb[b] = half[b];
      ed[d] = half[d];
      append_quad(p, c + ea, eb, ed);  // cross(e_b, e_d) = +e_a
      append_quad(p, c - ea, ed, eb);  // and -e_a
    }
    return primitive(std::move(p));
  }
  SceneBuilder& primitive(scene::Primitive p) {
    p.topology = scene::Topology::Triangles;
    scene::Mesh mesh;
    mesh.name = "mesh" + std::to_string(asset_.meshes.size());
    mesh.primitives.push_back(std::move(p));
    asset_.meshes.push_back(std::move(mesh));
    scene::Node node;
    node.name = asset_.meshes.back().name;
    node.mesh = static_cast<int>(asset_.meshes.size() - 1);
    return child(std::move(node));
  }
  SceneBuilder& light(glm::vec3 position, glm::quat orientation, float width, float height) {
    scene::AreaLight light;
    light.name = "area";
    light.width = width;
    light.height = height;
    asset_.area_lights.push_back(light);
    scene::Node node;
    node.name = "light";
    node.translation = position;
    node.rotation = orientation;
    node.area_light = static_cast<int>(asset_.area_lights.size() - 1);
    return child(std::move(node));
  }
  // Near and far are in the untransformed frame: the root's scale does not
  // reach a glTF camera's clip planes, so they are scaled here.
  SceneBuilder& camera(glm::vec3 position, glm::vec3 target, float znear = 0.1f, float zfar = 100.0f) {
    scene::Camera camera;
    camera.yfov = 0.8f;
    camera.znear = znear * scale_;
    camera.zfar = zfar * scale_;
    asset_.cameras.push_back(camera);
    scene::Node node;
    node.name = "camera";
    node.translation = position;
    node.rotation = facing(target - position);
    node.camera = static_cast<int>(asset_.cameras.size() - 1);
    return child(std::move(node));
  }
  std::shared_ptr<const scene::Asset> build() const { return std::make_shared<const scene::Asset>(asset_); }

 private:
  SceneBuilder& child(scene::Node node) {
    node.parent = 0;
    asset_.nodes[0].children.push_back(static_cast<int>(asset_.nodes.size()));
    asset_.nodes.push_back(std::move(node));
    return *this;
  }
  scene::Asset asset_;
  float scale_;
};

}  // namespace penumbra::render::scene_building
