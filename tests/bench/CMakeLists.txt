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
penumbra_add_output_test(bench_quick "bench: configs=11 ok=11 failed=0"
  $<TARGET_FILE:penumbra-bench> --quick --validate --techniques mvr,mvr_layered,mvr_multiview,pcss,vir --views 1,4
  --splat parallel,gs --native-splat --out ${CMAKE_BINARY_DIR}/bench-quick)
set_tests_properties(bench_quick PROPERTIES LABELS gpu FAIL_REGULAR_EXPRESSION "VUID-|validation errors")

# The ratio check (issue #13) on the quick scene: VIR (the hybrid) against MVR
# in one run, RMSE within 1.05x and no holes (tools/bench/scripts/vir_ratio_check.py).
# The script's own test feeds it broken rows it must fail.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bench_vir_ratio_run
  COMMAND penumbra-bench --quick --validate --techniques mvr,vir --vir-set hybrid=1 --views 1,8
          --out ${CMAKE_BINARY_DIR}/bench-vir-ratio --fit-costs ${CMAKE_BINARY_DIR}/bench-vir-ratio/costs.json)
# Its exit code decides (as in penumbra_add_output_test, tests/CMakeLists.txt);
# a configuration that fails leaves a row the check then rejects.
set_tests_properties(bench_vir_ratio_run PROPERTIES LABELS gpu FIXTURES_SETUP vir_ratio
  FAIL_REGULAR_EXPRESSION "VUID-|validation errors|failed=[1-9]")
add_test(NAME bench_vir_ratio_check
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/bench/scripts/vir_ratio_check.py
          ${CMAKE_BINARY_DIR}/bench-vir-ratio/results.json)
set_tests_properties(bench_vir_ratio_check PROPERTIES LABELS gpu FIXTURES_REQUIRED vir_ratio)
add_test(NAME vir_ratio_check_script
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/vir_ratio_check_test.py)
set_tests_properties(vir_ratio_check_script PROPERTIES LABELS unit)

# The cost constants that run fitted (--fit-costs) load back into the hybrid
# (--vir-costs); a broken file is refused with exit status 2 before anything runs.
add_test(NAME bench_vir_costs_load
  COMMAND penumbra-bench --quick --validate --no-ground-truth --techniques vir --vir-set hybrid=1 --views 8
          --vir-costs ${CMAKE_BINARY_DIR}/bench-vir-ratio/costs.json --out ${CMAKE_BINARY_DIR}/bench-vir-costs)
set_tests_properties(bench_vir_costs_load PROPERTIES LABELS gpu FIXTURES_REQUIRED vir_ratio
  FAIL_REGULAR_EXPRESSION "VUID-|validation errors|failed=[1-9]")
add_test(NAME bench_vir_costs_refused
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:penumbra-bench> -DOUT=${CMAKE_BINARY_DIR}/bench-vir-costs-bad
          -P ${CMAKE_CURRENT_SOURCE_DIR}/vir_costs_refused.cmake)
set_tests_properties(bench_vir_costs_refused PROPERTIES LABELS unit)
