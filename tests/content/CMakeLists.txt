# Content generator tests.
# Unit tests of the generator's stages (label unit, so the sanitizer build runs them too).
add_executable(contentgen_tests contentgen_test.cpp shape_scene_test.cpp)
target_link_libraries(contentgen_tests PRIVATE penumbra_contentgen GTest::gtest_main)
penumbra_warnings(contentgen_tests)
gtest_discover_tests(contentgen_tests TEST_PREFIX contentgen. PROPERTIES LABELS unit)

# The generated and committed files (label `content`): the Khronos glTF validator,
# determinism, triangle budgets. They need node and the validator
# (tools/contentgen/install_validator.sh); without node they are skipped.
foreach(mode validate committed determinism counts)
  add_test(NAME content_${mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/content_test.sh ${mode} $<TARGET_FILE:penumbra-contentgen>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${mode})
  set_tests_properties(content_${mode} PROPERTIES
    LABELS content SKIP_RETURN_CODE 77 TIMEOUT 120
    ENVIRONMENT "GLTF_VALIDATOR_PREFIX=${CMAKE_BINARY_DIR}/node")
endforeach()
