# The Vulkan device layer: instance/device, resources, pipelines, descriptors,
# timestamps, labels, swapchain, readback. See device.h for where to start.
penumbra_module(gpu
  SOURCES
    barrier.cpp
    buffer.cpp
    commands.cpp
    debug_label.cpp
    descriptors.cpp
    device.cpp
    driver_pinning.cpp
    features.cpp
    gpu_timer.cpp
    image.cpp
    instance.cpp
    memory.cpp
    physical_device.cpp
    pipeline.cpp
    readback.cpp
    shader.cpp
    shader_reflection.cpp
    swapchain.cpp
    vk_check.cpp
  DEPS penumbra::core Vulkan::Vulkan glfw
  PRIVATE_DEPS PkgConfig::STB spirv-cross-core ${CMAKE_DL_LIBS})
# load_shader finds build/shaders by default; $PENUMBRA_SHADER_DIR overrides.
target_compile_definitions(penumbra_gpu PUBLIC PENUMBRA_SHADER_DIR="${CMAKE_BINARY_DIR}/shaders")
# VK_CHECK messages print paths relative to the source tree.
target_compile_definitions(penumbra_gpu PRIVATE PENUMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(PENUMBRA_TESTS)
  add_subdirectory(testing)
endif()
