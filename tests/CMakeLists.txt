include(GoogleTest)
# Test labels: unit (no Vulkan), gpu (lavapipe under validation), window (Xvfb),
# content (generated glTF through the Khronos validator; needs node).
add_subdirectory(core)
add_subdirectory(ecs)
add_subdirectory(scene)
add_subdirectory(anim)
add_subdirectory(fg)
add_subdirectory(gpu)
add_subdirectory(fg_vulkan)
add_subdirectory(render)
add_subdirectory(content)
add_subdirectory(gltf_tool)
