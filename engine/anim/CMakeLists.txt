# Animation: sampling glTF clips, clip playback, node hierarchy world
# matrices, skin joint matrices and the CPU reference skinning, and the ECS
# systems that run them each frame. Reads the plain structs of scene/asset.h
# only (header-only), so it does not link the importer.
penumbra_module(anim
  SOURCES
    clip.cpp
    hierarchy.cpp
    sampler.cpp
    skinning.cpp
    animation_systems.cpp
  DEPS penumbra::core penumbra::ecs glm::glm)
