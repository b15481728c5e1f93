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

# penumbra_bench_driver: the benchmark without the GPU — command line and sweep,
# ground truth and error measurement of one run, the loop over configurations.
# Tests drive it with a fake Runner (runner.h).
add_library(penumbra_bench_driver STATIC sweep.cpp evaluate.cpp driver.cpp)
target_link_libraries(penumbra_bench_driver
  PUBLIC penumbra_bench_report penumbra::groundtruth penumbra::metrics glm::glm
  PRIVATE CLI11::CLI11)
target_compile_definitions(penumbra_bench_driver PRIVATE
  PENUMBRA_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/content/scene_10k.gltf"
  PENUMBRA_LADDER_DIR="${CMAKE_BINARY_DIR}/content")
penumbra_warnings(penumbra_bench_driver)

# penumbra-bench (build/bin/ like every executable): gpu_runner.cpp is the
# renderer side of runner.h.
add_executable(penumbra-bench bench_main.cpp gpu_runner.cpp fit_costs.cpp)
target_link_libraries(penumbra-bench PRIVATE penumbra_bench_driver penumbra::frame penumbra::splat_native)
penumbra_warnings(penumbra-bench)
