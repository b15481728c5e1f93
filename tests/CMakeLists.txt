include(GoogleTest)
# Helpers every test folder may use (tests/support/).
add_library(penumbra_test_support INTERFACE)
target_include_directories(penumbra_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(penumbra_test_support INTERFACE penumbra::core GTest::gtest)
# A test of an executable's output: it passes when the command exits 0 and its
# output matches EXPECT (tests/support/run_and_match.cmake; CTest's own pass
# regex ignores the exit status). Name targets by $<TARGET_FILE:...>.
function(penumbra_add_output_test name expect)
  string(JOIN "^^" command ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" "-DEXPECT=${expect}"
                                -P ${PROJECT_SOURCE_DIR}/tests/support/run_and_match.cmake)
endfunction()
# The helper itself: a matching run that exits 3, and a clean run whose output
# does not match, must both fail.
penumbra_add_output_test(output_test_passes "the line" sh -c "echo the line")
penumbra_add_output_test(output_test_fails_on_exit_status "the line" sh -c "echo the line && exit 3")
penumbra_add_output_test(output_test_fails_on_output "the line" sh -c "echo another line")
set_tests_properties(output_test_passes output_test_fails_on_exit_status output_test_fails_on_output
                     PROPERTIES LABELS unit)
set_tests_properties(output_test_fails_on_exit_status output_test_fails_on_output PROPERTIES WILL_FAIL TRUE)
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
add_subdirectory(game)
add_subdirectory(content)
add_subdirectory(gltf_tool)
add_subdirectory(lights)
add_subdirectory(bench)
add_subdirectory(metrics)
add_subdirectory(groundtruth)
add_subdirectory(splat_native)
