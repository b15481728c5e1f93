# tools
add_subdirectory(ecs_bench)
add_subdirectory(contentgen)
add_subdirectory(gltf_tool)
add_subdirectory(bench)
add_subdirectory(splat_native)
