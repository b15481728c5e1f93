# Google Benchmark comparisons of the ECS against naive baselines (an array of
# structs with optional components, and heap-allocated objects). Results and
# the command that produced them: docs/BENCHMARKS.md.
if(PENUMBRA_BENCHMARKS)
  add_executable(ecs_bench iterate_bench.cpp churn_bench.cpp schedule_bench.cpp)
  target_link_libraries(ecs_bench PRIVATE penumbra::ecs benchmark::benchmark_main)
  penumbra_warnings(ecs_bench)
endif()
