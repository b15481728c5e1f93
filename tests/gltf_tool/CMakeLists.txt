add_executable(gltf_tool_tests dump_skinned_test.cpp)
target_link_libraries(gltf_tool_tests PRIVATE penumbra_gltf_tool nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(gltf_tool_tests PRIVATE PENUMBRA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  PENUMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
penumbra_warnings(gltf_tool_tests)
gtest_discover_tests(gltf_tool_tests PROPERTIES LABELS unit)

# The tool itself: dump-skinned writes the file.
add_test(NAME gltf_tool_dump_skinned
  COMMAND penumbra-gltf dump-skinned ${PROJECT_SOURCE_DIR}/../shared/gltf-samples/CesiumMan/glTF-Binary/CesiumMan.glb
          --anim 0 --times 0,0.5,1 --out ${CMAKE_CURRENT_BINARY_DIR}/cesium_man.json)
set_tests_properties(gltf_tool_dump_skinned PROPERTIES LABELS unit)
