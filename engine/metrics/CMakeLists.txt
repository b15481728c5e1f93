# Image comparison for shadow techniques: error statistics against a reference
# visibility image, PFM files, false-colour PNG maps. No Vulkan: the Embree
# ground truth (groundtruth/) and the GPU captures both feed it plain floats.
penumbra_module(metrics
  SOURCES
    error_stats.cpp
    pfm.cpp
    png.cpp
  DEPS penumbra::core
  # Debian's libstb ships the stb_image_write implementation, so nothing here
  # defines STB_IMAGE_WRITE_IMPLEMENTATION (and gpu/ does not either).
  PRIVATE_DEPS PkgConfig::STB)
