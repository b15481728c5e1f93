# GPU tests: lavapipe under VK_LAYER_KHRONOS_validation (GpuTest fails a test
# on any validation error). Window* tests need an X display (xvfb-run) and
# skip without one; they carry the window label instead of gpu.
add_executable(gpu_tests
  compute_test.cpp
  device_test.cpp
  frame_resources_test.cpp
  shared_memory_test.cpp
  image_test.cpp
  test_pipelines.cpp
  shader_reflection_test.cpp
  timer_test.cpp
  vk_check_test.cpp
  window_test.cpp)
target_link_libraries(gpu_tests PRIVATE penumbra::gpu penumbra::fg_vulkan penumbra::gpu_testing GTest::gtest_main PkgConfig::STB glfw)
penumbra_warnings(gpu_tests)
add_dependencies(gpu_tests penumbra_shaders)
# VK_ICD_FILENAMES unset: the loader finds lavapipe (and any real driver) itself.
gtest_discover_tests(gpu_tests TEST_FILTER "-Window*"
  PROPERTIES LABELS gpu ENVIRONMENT_MODIFICATION "VK_ICD_FILENAMES=unset:")
gtest_discover_tests(gpu_tests TEST_FILTER "Window*"
  PROPERTIES LABELS window ENVIRONMENT_MODIFICATION "VK_ICD_FILENAMES=unset:")
# The window tests once more under a virtual X server, so CI (no display)
# runs them instead of skipping: window, surface, swapchain, resize, recreate.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  penumbra_add_output_test(gpu_window_tests_xvfb "\\[  PASSED  \\] [1-9][0-9]* test"
    ${XVFB_RUN} -a $<TARGET_FILE:gpu_tests> --gtest_filter=Window*)
  set_tests_properties(gpu_window_tests_xvfb PROPERTIES LABELS window FAIL_REGULAR_EXPRESSION "SKIPPED|FAILED")
endif()
# The memory groups once more under synchronization validation: the barrier
# from one group member's last use to the next one's first is what it checks.
add_test(NAME gpu_shared_memory_sync_validation COMMAND gpu_tests --gtest_filter=SharedMemory*)
set_tests_properties(gpu_shared_memory_sync_validation PROPERTIES LABELS gpu
  ENVIRONMENT PENUMBRA_SYNC_VALIDATION=1 FAIL_REGULAR_EXPRESSION "FAILED|SKIPPED")
