penumbra_module(render
  SOURCES mesh_shapes.cpp mesh_outline.cpp view_math.cpp builtin_scene.cpp systems.cpp renderer.cpp frame_passes.cpp frame_loop.cpp render_systems.cpp gpu_skinning.cpp skinning_system.cpp asset_scene.cpp area_shadows.cpp area_shadow_maps.cpp area_shadow_readbacks.cpp hybrid_raster.cpp depth_rendering.cpp readback_pass.cpp debug_view.cpp shadow_settings_schema.cpp
  DEPS penumbra::ecs penumbra::anim penumbra::scene penumbra::lights penumbra::points penumbra::fg_vulkan glm::glm meshoptimizer::meshoptimizer)
target_include_directories(penumbra_render PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
add_dependencies(penumbra_render penumbra_shaders)
