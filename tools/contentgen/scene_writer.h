// Assembles the demo scene as a tinygltf model and writes it as .gltf (with an
// external .bin next to it) or .glb.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh.h"
#include "occluders.h"
#include "skeleton.h"

namespace penumbra::contentgen {

struct Character {
  std::string name;       // node name; its clips are "<name>/walk" and "<name>/idle"
  glm::vec3 translation;  // the root node (parent of the hips) on the ground
  float yaw = 0.0f;
  glm::vec4 color{1.0f};  // base colour of its material
  int body = 0;           // index into SceneContent::bodies
};

struct SceneContent {
  std::vector<MeshData> bodies;  // shared by the characters that name them (each has its own skin and material)
  std::vector<Character> characters;
  std::vector<StaticObject> statics;  // ground first; material 0 ground, 1 occluder, 2 rock, 3 grass
  std::vector<Clip> clips;            // walk, idle
};

// Writes `path` (.gltf or .glb by extension). Returns an empty string or the error.
std::string write_scene(const SceneContent& scene, const std::string& path);

}  // namespace penumbra::contentgen
