# The demo's library: controls and scripts (unit), the session on the GPU,
# and the executable end to end (label demo: a window under Xvfb, a soak).
add_executable(game_unit_tests script_test.cpp controls_test.cpp options_test.cpp frame_stats_test.cpp)
target_link_libraries(game_unit_tests PRIVATE penumbra_game GTest::gtest_main)
penumbra_warnings(game_unit_tests)
gtest_discover_tests(game_unit_tests PROPERTIES LABELS unit)

add_executable(game_tests session_test.cpp overlay_test.cpp)
# ImGui too: the overlay tests move its mouse (imgui.h) and find its items (imgui_internal.h).
target_link_libraries(game_tests PRIVATE penumbra_game penumbra::gpu_testing penumbra_test_support GTest::gtest_main
  PkgConfig::IMGUI)
target_compile_definitions(game_tests PRIVATE PENUMBRA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  PENUMBRA_CONTENT_DIR="${PROJECT_SOURCE_DIR}/content")
penumbra_warnings(game_tests)
gtest_discover_tests(game_tests PROPERTIES LABELS gpu)
# The same once more with synchronization validation on (as render_tests).
add_test(NAME game_tests_sync_validation COMMAND game_tests)
set_tests_properties(game_tests_sync_validation PROPERTIES LABELS gpu ENVIRONMENT PENUMBRA_SYNC_VALIDATION=1)

add_executable(demo_run_tests demo_run_test.cpp)
target_link_libraries(demo_run_tests PRIVATE penumbra_game penumbra::gpu_testing GTest::gtest_main PkgConfig::STB)
target_compile_definitions(demo_run_tests PRIVATE PENUMBRA_DEMO_BINARY="$<TARGET_FILE:penumbra>"
  PENUMBRA_CONTENT_DIR="${PROJECT_SOURCE_DIR}/content")
add_dependencies(demo_run_tests penumbra)
penumbra_warnings(demo_run_tests)
gtest_discover_tests(demo_run_tests PROPERTIES LABELS demo)
