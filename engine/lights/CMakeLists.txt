# Area lights on the CPU: sample positions on a rectangular light (the views
# of a many-view soft shadow), the perspective frustum each view renders its
# shadow map with, and the Poisson disk PCSS filters with. Pure glm, no Vulkan.
penumbra_module(lights
  SOURCES
    area_light.cpp
    light_view.cpp
    poisson_disk.cpp
  DEPS penumbra::core glm::glm)
