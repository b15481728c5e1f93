add_executable(bench_report_tests
  results_io_test.cpp
  pareto_test.cpp
  svg_plots_test.cpp
  progress_bar_test.cpp)
target_link_libraries(bench_report_tests PRIVATE penumbra_bench_report penumbra_test_support nlohmann_json::nlohmann_json
  GTest::gtest_main)
penumbra_warnings(bench_report_tests)
gtest_discover_tests(bench_report_tests PROPERTIES LABELS unit)
