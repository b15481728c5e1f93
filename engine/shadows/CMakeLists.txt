# The area light's soft shadows: one technique a frame behind one interface
# (shadow_technique.h) — MVR and PCSS over rasterized maps (raster_maps.h),
# VIR over splatted points with the hybrid's raster meshes — and what they
# share (area_shadows.h).
penumbra_module(shadows
  SOURCES area_shadows.cpp raster_maps.cpp mvr_shadows.cpp pcss_shadows.cpp vir_shadows.cpp
          hybrid_raster.cpp
  DEPS penumbra::render penumbra::points penumbra::lights penumbra::fg_vulkan glm::glm)
