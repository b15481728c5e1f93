# VIR (View Independent Rasterization): triangles turned into point sets for
# many views at once, the views' depth buffers splatted from them, and their
# resolve. One folder per part (README.md): sets/, generation/, splat/,
# hybrid/ (raster or points per mesh), resolve/.
penumbra_module(points
  SOURCES vir_points.cpp
          sets/point_set_buffers.cpp sets/static_maps.cpp
          generation/point_generation.cpp generation/draw_windows.cpp generation/vir_graphics.cpp
          splat/point_splats.cpp splat/buffer_splat.cpp splat/splat_pipelines.cpp
          hybrid/raster_or_points.cpp hybrid/hybrid_costs.cpp
          resolve/vir_resolve.cpp resolve/sampling_view.cpp
  DEPS penumbra::fg_vulkan penumbra::lights glm::glm
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(penumbra_points PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
add_dependencies(penumbra_points penumbra_shaders)
