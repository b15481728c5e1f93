cmake_minimum_required(VERSION 3.25)
project(Penumbra VERSION 0.1 LANGUAGES C CXX)

# One project for the engine, the demo, the tools and the tests. Every build
# output lands in the build tree; executables in build/bin/.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(PENUMBRA_TESTS "Build the test suite" ON)
option(PENUMBRA_BENCHMARKS "Build the Google Benchmark tools" ON)
option(PENUMBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PenumbraWarnings)
include(PenumbraShaders)

if(PENUMBRA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies, all from Debian 12 packages -------------------------------
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(glslang REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(embree 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(meshoptimizer REQUIRED)  # the raster outlines of VIR's hybrid (render/mesh_outline.cpp)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Debian's OpenSubdiv CMake config names a static libosdCPU.a that the package
# does not ship, so find the shared library directly.
find_library(OSD_CPU_LIBRARY osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
if(PENUMBRA_TESTS)
  find_package(GTest REQUIRED)
endif()
if(PENUMBRA_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(game)
add_subdirectory(tools)
if(PENUMBRA_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
