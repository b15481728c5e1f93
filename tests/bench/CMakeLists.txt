add_executable(bench_report_tests
  results_io_test.cpp
  pareto_test.cpp
  svg_plots_test.cpp
  progress_bar_test.cpp)
target_link_libraries(bench_report_tests PRIVATE penumbra_bench_report penumbra_test_support nlohmann_json::nlohmann_json
  GTest::gtest_main)
penumbra_warnings(bench_report_tests)
gtest_discover_tests(bench_report_tests PROPERTIES LABELS unit)

# The benchmark driver without a GPU: command line, sweep, and the loop with a fake Runner.
add_executable(bench_driver_tests sweep_test.cpp driver_test.cpp)
target_link_libraries(bench_driver_tests PRIVATE penumbra_bench_driver penumbra_test_support GTest::gtest_main)
penumbra_warnings(bench_driver_tests)
gtest_discover_tests(bench_driver_tests PROPERTIES LABELS unit)

# The benchmark itself at CI size on lavapipe, under validation: every
# configuration runs, is compared with the ray-traced reference and lands in
# the CSV. Times are recorded, never asserted.
add_test(NAME bench_quick
  COMMAND penumbra-bench --quick --validate --techniques mvr,mvr_layered,mvr_multiview,pcss,vir --views 1,4
          --splat parallel,gs --native-splat --out ${CMAKE_BINARY_DIR}/bench-quick)
set_tests_properties(bench_quick PROPERTIES LABELS gpu
  PASS_REGULAR_EXPRESSION "bench: configs=11 ok=11 failed=0"
  FAIL_REGULAR_EXPRESSION "VUID-|validation errors")
