# libFuzzer target for the glTF importer, as its own small CMake project
# because it needs clang (-fsanitize=fuzzer), which the main g++ build lacks:
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14
#   cmake --build build-fuzz && build-fuzz/gltf_import_fuzz -max_total_time=60 <corpus>
# run_fuzz.sh does all of it, seeds included.
cmake_minimum_required(VERSION 3.25)
project(PenumbraFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED stb)  # headers only: stb_image is compiled here, instrumented

set(root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
file(GLOB scene_sources ${root}/engine/scene/*.cpp)
file(GLOB core_sources ${root}/engine/core/*.cpp)

add_executable(gltf_import_fuzz gltf_import_fuzz.cpp stb_image_impl.cpp ${scene_sources} ${core_sources})
target_include_directories(gltf_import_fuzz PRIVATE ${root}/engine)
target_include_directories(gltf_import_fuzz SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(gltf_import_fuzz PRIVATE glm::glm nlohmann_json::nlohmann_json)
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(gltf_import_fuzz PRIVATE ${sanitizers})
target_link_options(gltf_import_fuzz PRIVATE ${sanitizers})
