# The area light's soft shadows: the techniques' maps (MVR's rasterized
# views, PCSS's one map, VIR's splatted points with the hybrid's raster
# meshes) and their resolves into the camera's visibility image.
penumbra_module(shadows
  SOURCES area_shadows.cpp area_shadow_maps.cpp area_shadow_readbacks.cpp hybrid_raster.cpp
  DEPS penumbra::render penumbra::points penumbra::lights penumbra::fg_vulkan glm::glm)
