#include "render/builtin_scene.h"

#include "render/components.h"

namespace penumbra::render {

std::vector<MeshData> builtin_meshes() {
  std::vector<MeshData> meshes(kBuiltinMeshCount);
  meshes[kMeshPlane] = make_plane(12.0f);
  meshes[kMeshCube] = make_cube();
  meshes[kMeshSphere] = make_sphere(24, 48);
  return meshes;
}

BuiltinSceneEntities create_builtin_scene(ecs::Registry& registry, float aspect) {
  BuiltinSceneEntities scene;
  const std::vector<MeshData> meshes = builtin_meshes();
  auto shape = [&](uint32_t mesh, glm::vec3 translation, glm::vec3 scale, glm::vec4 color) {
    ecs::Entity e = registry.create();
    registry.add(e, Transform{translation, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), scale});
    registry.add(e, WorldMatrix{});
    registry.add(e, MeshInstance{mesh, color, mesh_bounds(meshes[mesh])});
    return e;
  };
  scene.ground = shape(kMeshPlane, {0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, {0.75f, 0.75f, 0.72f, 1.0f});
  scene.spinning_cube = shape(kMeshCube, {0.0f, 0.75f, 0.0f}, glm::vec3(1.5f), {0.85f, 0.35f, 0.25f, 1.0f});
  registry.add(scene.spinning_cube, Spin{{0.0f, 1.0f, 0.0f}, 0.6f});
  scene.sphere = shape(kMeshSphere, {-2.6f, 1.0f, 1.6f}, glm::vec3(1.0f), {0.3f, 0.55f, 0.85f, 1.0f});
  scene.pillar = shape(kMeshCube, {2.2f, 1.25f, -1.8f}, {0.6f, 2.5f, 0.6f}, {0.4f, 0.75f, 0.35f, 1.0f});

  scene.camera = registry.create();
  Camera camera;
  camera.aspect = aspect;
  registry.add(scene.camera, camera);

  scene.light = registry.create();
  registry.add(scene.light, DirectionalLight{});

  scene.frame = registry.create();
  registry.add(scene.frame, FramePacket{});
  return scene;
}

}  // namespace penumbra::render
