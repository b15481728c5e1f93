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
# A test of a file an executable writes: it passes when the command exits 0
# and OUTPUT equals the committed GOLDEN (tests/support/run_and_compare_golden.cmake;
# PENUMBRA_UPDATE_GOLDEN=1 rewrites GOLDEN and fails).
function(penumbra_add_golden_output_test name output golden)
  string(JOIN "^^" command ${ARGN})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" "-DOUTPUT=${output}" "-DGOLDEN=${golden}"
                                -P ${PROJECT_SOURCE_DIR}/tests/support/run_and_compare_golden.cmake)
endfunction()
# The helper itself: a matching run that exits 3, and a clean run whose output
# does not match, must both fail.
penumbra_add_output_test(output_test_passes "the line" sh -c "echo the line")
penumbra_add_output_test(output_test_fails_on_exit_status "the line" sh -c "echo the line && exit 3")
penumbra_add_output_test(output_test_fails_on_output "the line" sh -c "echo another line")
set_tests_properties(output_test_passes output_test_fails_on_exit_status output_test_fails_on_output
                     PROPERTIES LABELS unit)
set_tests_properties(output_test_fails_on_exit_status output_test_fails_on_output PROPERTIES WILL_FAIL TRUE)
# The golden helper: a file equal to the golden passes; a different file, and
# an equal one from a command that exits 3, must fail.
set(golden_self_out ${CMAKE_CURRENT_BINARY_DIR}/golden_self_test.txt)
set(golden_self ${CMAKE_CURRENT_SOURCE_DIR}/support/golden_self_test.txt)
penumbra_add_golden_output_test(golden_test_passes ${golden_self_out} ${golden_self}
  sh -c "echo the line > ${golden_self_out}")
penumbra_add_golden_output_test(golden_test_fails_on_difference ${golden_self_out} ${golden_self}
  sh -c "echo another line > ${golden_self_out}")
penumbra_add_golden_output_test(golden_test_fails_on_exit_status ${golden_self_out} ${golden_self}
  sh -c "echo the line > ${golden_self_out} && exit 3")
set_tests_properties(golden_test_passes golden_test_fails_on_difference golden_test_fails_on_exit_status
                     PROPERTIES LABELS unit RESOURCE_LOCK golden_self_test
                                ENVIRONMENT PENUMBRA_UPDATE_GOLDEN=0)  # an update run must not rewrite this one
set_tests_properties(golden_test_fails_on_difference golden_test_fails_on_exit_status PROPERTIES WILL_FAIL TRUE)
# Test labels: unit (no Vulkan), gpu (lavapipe under validation), window (Xvfb),
# content (generated glTF through the Khronos validator; needs node), scale
# (generated 8 M- and 16 M-triangle scenes; the normal build only).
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
