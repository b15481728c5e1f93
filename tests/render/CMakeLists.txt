add_executable(render_tests first_frame_test.cpp timing_fallback_test.cpp gpu_skinning_test.cpp skinning_agreement_test.cpp skinning_system_test.cpp asset_scene_test.cpp area_shadow_test.cpp shadow_stress_test.cpp shadow_stress_limits_test.cpp vir_test.cpp image_compare.cpp
  ${PROJECT_SOURCE_DIR}/tests/gpu/test_pipelines.cpp)
target_sources(render_tests PRIVATE render_systems_test.cpp frame_capture_test.cpp draw_windows_test.cpp vir_culling_test.cpp vir_frame_cost_test.cpp vir_lattice_test.cpp vir_hybrid_test.cpp vir_fast_pass_test.cpp
  hybrid_costs_test.cpp outline_levels_test.cpp shadow_settings_schema_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/shadow_probe.cpp ${PROJECT_SOURCE_DIR}/tests/support/broken_variants.cpp)
target_link_libraries(render_tests PRIVATE penumbra::frame penumbra::scene penumbra::anim penumbra::gpu_testing penumbra_test_support
  penumbra::splat_native
  penumbra::groundtruth penumbra::metrics
  GTest::gtest_main PkgConfig::STB)
target_compile_definitions(render_tests PRIVATE PENUMBRA_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PENUMBRA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared" PENUMBRA_CONTENT_DIR="${PROJECT_SOURCE_DIR}/content")
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR})
penumbra_warnings(render_tests)
gtest_discover_tests(render_tests PROPERTIES LABELS gpu)
# The same frame tests once more with synchronization validation on.
add_test(NAME render_tests_sync_validation COMMAND render_tests)
set_tests_properties(render_tests_sync_validation PROPERTIES LABELS gpu ENVIRONMENT PENUMBRA_SYNC_VALIDATION=1)

# The shadow stress cases' determinism across lavapipe's thread counts: the
# same frame under LP_NUM_THREADS=1 and =2 writes its visibility hashes to a
# file each; the two files must be identical.
foreach(threads 1 2)
  add_test(NAME shadow_stress_determinism_lp${threads}
    COMMAND render_tests --gtest_filter=ShadowStress.Determinism*)
  set_tests_properties(shadow_stress_determinism_lp${threads} PROPERTIES LABELS gpu
    FIXTURES_SETUP shadow_stress_determinism
    ENVIRONMENT "LP_NUM_THREADS=${threads};PENUMBRA_DETERMINISM_OUT=${CMAKE_CURRENT_BINARY_DIR}/determinism_lp${threads}.txt")
endforeach()
add_test(NAME shadow_stress_determinism_compare
  COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/determinism_lp1.txt
          ${CMAKE_CURRENT_BINARY_DIR}/determinism_lp2.txt)
set_tests_properties(shadow_stress_determinism_compare PROPERTIES LABELS gpu
  FIXTURES_REQUIRED shadow_stress_determinism)

# VIR's determinism across lavapipe's thread counts, the same way.
foreach(threads 1 2)
  add_test(NAME vir_determinism_lp${threads} COMMAND render_tests --gtest_filter=VirTest.Determinism*)
  set_tests_properties(vir_determinism_lp${threads} PROPERTIES LABELS gpu FIXTURES_SETUP vir_determinism
    ENVIRONMENT "LP_NUM_THREADS=${threads};PENUMBRA_VIR_DETERMINISM_OUT=${CMAKE_CURRENT_BINARY_DIR}/vir_determinism_lp${threads}.txt")
endforeach()
add_test(NAME vir_determinism_compare
  COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/vir_determinism_lp1.txt
          ${CMAKE_CURRENT_BINARY_DIR}/vir_determinism_lp2.txt)
set_tests_properties(vir_determinism_compare PROPERTIES LABELS gpu FIXTURES_REQUIRED vir_determinism)

# The demo executable itself: headless run under validation with every output.
penumbra_add_output_test(demo_headless
  "summary: frames=5 median_frame_ms=[0-9.]+ p95_frame_ms=[0-9.]+ fps=[0-9.]+ validation_errors=0"
  $<TARGET_FILE:penumbra> --headless --frames 5 --validate --width 320 --height 180
  --capture ${CMAKE_CURRENT_BINARY_DIR}/demo.png --trace ${CMAKE_CURRENT_BINARY_DIR}/demo_trace.json
  --dump-graph ${CMAKE_CURRENT_BINARY_DIR}/demo_plan.txt)
set_tests_properties(demo_headless PROPERTIES LABELS gpu)
penumbra_add_output_test(demo_headless_no_shadow
  "culled: mvr_shadow_maps \\(3 frames\\).*culled: shadow_resolve \\(3 frames\\)"
  $<TARGET_FILE:penumbra> --headless --frames 3 --validate --no-shadow --width 320 --height 180)
set_tests_properties(demo_headless_no_shadow PROPERTIES LABELS gpu)
penumbra_add_output_test(demo_headless_builtin_no_shadow "culled: shadow_map \\(3 frames\\)"
  $<TARGET_FILE:penumbra> --headless --frames 3 --validate --scene builtin --no-shadow --width 320 --height 180)
set_tests_properties(demo_headless_builtin_no_shadow PROPERTIES LABELS gpu)
# The plan of the demo's own frame (the third: the kept static maps' passes
# skipped), overlay included, against golden/demo_plan_<case>.txt, for VIR,
# MVR, PCSS and no shadow. PENUMBRA_UPDATE_GOLDEN=1 rewrites them and fails.
foreach(case vir mvr pcss no_shadow)
  set(args --technique ${case})
  if(case STREQUAL "no_shadow")
    set(args --no-shadow)
  endif()
  set(plan ${CMAKE_CURRENT_BINARY_DIR}/demo_plan_${case}.txt)
  penumbra_add_golden_output_test(demo_plan_${case} ${plan} ${CMAKE_CURRENT_SOURCE_DIR}/golden/demo_plan_${case}.txt
    $<TARGET_FILE:penumbra> --headless --frames 3 --validate --width 320 --height 180 ${args} --dump-graph ${plan})
  set_tests_properties(demo_plan_${case} PROPERTIES LABELS gpu)
endforeach()
# Scenes past VIR's limits (label scale: generated here, not committed; the
# normal build only, about a minute): 8 M and 16 M triangles render under
# validation. The 16 M scene's index buffer (192 MB) exceeds one storage
# binding and its ground (4.64 M triangles) one dispatch: the point generation
# reads them through windows and pieces; its static set needs more candidates
# than one binding holds, which is said once, and the hybrid rasterizes the
# largest mesh instead until the set fits; never a crash.
foreach(size 8m 16m)
  set(big ${CMAKE_CURRENT_BINARY_DIR}/scale/scene_${size}.glb)
  add_test(NAME scale_scene_${size}_generate
           COMMAND $<TARGET_FILE:penumbra-contentgen> --out ${big} --complexity ${size})
  set_tests_properties(scale_scene_${size}_generate PROPERTIES LABELS scale FIXTURES_SETUP scale_${size})
  # 16 M: the static set's first generation outgrows one binding; its
  # counters arrive two frames later, the hybrid then rasterizes the largest
  # mesh (the 4.64 M-triangle ground) and the set made again fits: 5 frames.
  set(frames 3)
  if(size STREQUAL "16m")
    set(frames 5)
  endif()
  # Within the device's memory: VK_EXT_memory_budget's budget, or the heap's size where the device lacks it.
  set(expect "device memory: peak_mb=[0-9.]+ held_at_end_mb=[0-9.]+ budget_mb=[0-9.]+ [(][^)]+[)] within_budget=yes\nsummary: frames=${frames} median_frame_ms=[0-9.]+ p95_frame_ms=[0-9.]+ fps=[0-9.]+ validation_errors=0")
  if(size STREQUAL "16m")
    set(expect "needs more room than one storage binding holds.*mesh 0 [(][0-9]+ triangles[)] rasterized into the maps instead.*vir points [(]level 0[)]: static [0-9]+ from [0-9]+ triangles [(][^)]*overflow 0, .*${expect}")
  endif()
  penumbra_add_output_test(scale_scene_${size} "${expect}"
    $<TARGET_FILE:penumbra> --headless --frames ${frames} --validate --scene ${big} --width 320 --height 180)
  set_tests_properties(scale_scene_${size} PROPERTIES LABELS scale FIXTURES_REQUIRED scale_${size} RESOURCE_LOCK scale)
endforeach()
# Windowed under Xvfb: window, surface, swapchain, present; 0 validation errors.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  penumbra_add_output_test(demo_windowed_xvfb
    "windowed swapchain.*wrote screenshot ${CMAKE_CURRENT_BINARY_DIR}/demo_windowed.png.*summary: frames=20 median_frame_ms=[0-9.]+ p95_frame_ms=[0-9.]+ fps=[0-9.]+ validation_errors=0"
    ${XVFB_RUN} -a $<TARGET_FILE:penumbra> --frames 20 --validate --capture ${CMAKE_CURRENT_BINARY_DIR}/demo_windowed.png)
  set_tests_properties(demo_windowed_xvfb PROPERTIES LABELS window)
endif()
target_sources(render_tests PRIVATE receiver_bounds_test.cpp)
