add_executable(penumbra main.cpp options.cpp frame_stats.cpp demo_common.cpp headless.cpp windowed.cpp)
target_include_directories(penumbra PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(penumbra PRIVATE penumbra::render CLI11::CLI11 glfw)
penumbra_warnings(penumbra)
# The demo plays the committed default scene unless --scene names another.
target_compile_definitions(penumbra PRIVATE PENUMBRA_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/content/scene_10k.gltf")
