include(GoogleTest)
# Helpers every test folder may use (tests/support/).
add_library(penumbra_test_support INTERFACE)
target_include_directories(penumbra_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(penumbra_test_support INTERFACE penumbra::core GTest::gtest)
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
