#pragma once
// The built-in scene of the first frame: a ground plane, a few shapes (one
// spinning), a camera and one light, created as ECS entities.
#include <vector>

#include "ecs/registry.h"
#include "render/mesh_shapes.h"

namespace penumbra::render {

// Indices of the built-in meshes in the renderer's mesh table (see
// builtin_meshes()).
enum BuiltinMesh : uint32_t { kMeshPlane = 0, kMeshCube = 1, kMeshSphere = 2, kBuiltinMeshCount = 3 };

struct BuiltinSceneEntities {
  ecs::Entity ground;
  ecs::Entity spinning_cube;
  ecs::Entity sphere;
  ecs::Entity pillar;
  ecs::Entity camera;
  ecs::Entity light;
  ecs::Entity frame;  // holds the FramePacket
};

// The meshes, indexed by BuiltinMesh.
std::vector<MeshData> builtin_meshes();

BuiltinSceneEntities create_builtin_scene(ecs::Registry& registry, float aspect);

}  // namespace penumbra::render
