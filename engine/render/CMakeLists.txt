# The scene on the GPU and its shading: the scene's components and CPU
# systems, glTF scenes and skinning, the Renderer (depth prepass, the hard
# shadow, shading, debug views, present and readback), the shadow settings'
# table. The area light's shadows are engine/shadows; the frame is engine/frame.
penumbra_module(render
  SOURCES mesh_shapes.cpp mesh_outline.cpp view_math.cpp builtin_scene.cpp systems.cpp renderer.cpp frame_passes.cpp
          gpu_skinning.cpp skinning_system.cpp asset_scene.cpp depth_rendering.cpp readback_pass.cpp debug_view.cpp
          shadow_settings_schema.cpp
  DEPS penumbra::ecs penumbra::anim penumbra::scene penumbra::lights penumbra::points penumbra::fg_vulkan glm::glm meshoptimizer::meshoptimizer)
target_include_directories(penumbra_render PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
add_dependencies(penumbra_render penumbra_shaders)
