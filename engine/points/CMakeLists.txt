# VIR (View Independent Rasterization): triangles turned into point sets for
# many views at once, and the views' depth buffers splatted from them.
penumbra_module(points
  SOURCES vir_points.cpp point_set_buffers.cpp point_generation.cpp point_splats.cpp
          vir_graphics.cpp static_maps.cpp raster_or_points.cpp hybrid_costs.cpp
          buffer_splat.cpp
          splat_pipelines.cpp draw_windows.cpp
  DEPS penumbra::fg_vulkan penumbra::lights glm::glm
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(penumbra_points PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
add_dependencies(penumbra_points penumbra_shaders)
