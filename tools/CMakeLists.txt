# tools
add_subdirectory(ecs_bench)
