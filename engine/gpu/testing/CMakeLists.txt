# GpuTest, the validation fixture every GPU test folder (tests/gpu,
# tests/render, ...) derives from.
add_library(penumbra_gpu_testing STATIC gpu_test_fixture.cpp)
add_library(penumbra::gpu_testing ALIAS penumbra_gpu_testing)
target_link_libraries(penumbra_gpu_testing PUBLIC penumbra::gpu GTest::gtest)
penumbra_warnings(penumbra_gpu_testing)
