# penumbra_bench_report: how the soft-shadow benchmark writes its results —
# CSV and JSON tables, SVG plots (time against error, time against triangles),
# the Pareto front, and a progress bar. No Vulkan, so it is unit-tested alone.
# Code includes "bench/results_io.h" and so on (tools/ is on the include path).
add_library(penumbra_bench_report STATIC
  results_io.cpp
  pareto.cpp
  svg_axis.cpp
  svg_plots.cpp
  progress_bar.cpp)
target_include_directories(penumbra_bench_report PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(penumbra_bench_report PUBLIC penumbra::core PRIVATE nlohmann_json::nlohmann_json)
penumbra_warnings(penumbra_bench_report)
