# One static library per module; the order follows the dependency order.
add_subdirectory(core)
add_subdirectory(ecs)
add_subdirectory(scene)
add_subdirectory(anim)
add_subdirectory(fg)
add_subdirectory(gpu)
add_subdirectory(fg_vulkan)
add_subdirectory(render)
