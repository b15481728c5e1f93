# glTF importer tests. The corpora are read in place from shared/ beside the
# repository (CI keeps a copy of shared/ next to its clone).
set(PENUMBRA_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)
add_executable(scene_tests corpus_test.cpp samples_test.cpp crafted_test.cpp crafted_gltf.cpp schema_rules_test.cpp)
target_link_libraries(scene_tests PRIVATE penumbra::scene nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(scene_tests PRIVATE PENUMBRA_SHARED_DIR="${PENUMBRA_SHARED_DIR}")
penumbra_warnings(scene_tests)
gtest_discover_tests(scene_tests PROPERTIES LABELS unit)

# The command-line tool's exit codes: 0 for a file that loads, 2 for one rejected.
set(corpus ${PENUMBRA_SHARED_DIR}/gltf-conformance)
add_test(NAME gltf_tool_check_loads
  COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:penumbra-gltf> -DFILE=${corpus}/must-load/tinygltf/issue-492.glb
          -DEXPECT=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME gltf_tool_check_rejects
  COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:penumbra-gltf> -DFILE=${corpus}/must-reject/tinygltf/issue-416.gltf
          -DEXPECT=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(gltf_tool_check_loads gltf_tool_check_rejects PROPERTIES LABELS unit)
