# Ground truth for area-light visibility, ray traced on the CPU with Embree 3:
# an independent reference for the shadow-map techniques, with a noise floor
# and a disk cache. Images and error statistics come from metrics/.
penumbra_module(groundtruth
  SOURCES
    embree_scene.cpp
    visibility.cpp
    cache.cpp
  DEPS penumbra::core penumbra::metrics embree glm::glm
  PRIVATE_DEPS Threads::Threads)
