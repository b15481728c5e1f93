# The "native bound" for the GPU point splat: a multithreaded CPU atomic-min splat of points into
# many depth buffers, the reference the GPU compute splat's throughput is compared against.
add_library(penumbra_splat_native STATIC native_splat.cpp)
add_library(penumbra::splat_native ALIAS penumbra_splat_native)
target_include_directories(penumbra_splat_native PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(penumbra_splat_native PUBLIC glm::glm Threads::Threads)
penumbra_warnings(penumbra_splat_native)

# Its tests are in tests/splat_native.

if(PENUMBRA_BENCHMARKS)
  add_executable(splat_native_bench native_splat_bench.cpp)
  target_link_libraries(splat_native_bench PRIVATE penumbra::splat_native benchmark::benchmark_main)
  penumbra_warnings(splat_native_bench)
endif()
