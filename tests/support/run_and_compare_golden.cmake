# A test that passes only when COMMAND exits 0 and the file it writes,
# OUTPUT, equals the committed GOLDEN byte for byte. COMMAND's arguments are
# joined by "^^" (penumbra_add_golden_output_test in tests/CMakeLists.txt).
# With PENUMBRA_UPDATE_GOLDEN=1 in the environment GOLDEN is rewritten from
# OUTPUT and the test fails: an update never passes (review the diff, then
# run again without the variable).
string(REPLACE "^^" ";" command "${COMMAND}")
file(REMOVE "${OUTPUT}")
execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
message("${output}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "exit status ${status} from: ${command}")
endif()
if(NOT EXISTS "${OUTPUT}")
  message(FATAL_ERROR "the command wrote no ${OUTPUT}")
endif()
if("$ENV{PENUMBRA_UPDATE_GOLDEN}" STREQUAL "1")
  file(COPY_FILE "${OUTPUT}" "${GOLDEN}")
  message(FATAL_ERROR "rewrote ${GOLDEN} (PENUMBRA_UPDATE_GOLDEN=1): review the diff and run again without it")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUTPUT}" "${GOLDEN}" RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  execute_process(COMMAND diff -u "${GOLDEN}" "${OUTPUT}" OUTPUT_VARIABLE diff_text ERROR_QUIET)
  message("${diff_text}")
  message(FATAL_ERROR "${OUTPUT} differs from ${GOLDEN} (PENUMBRA_UPDATE_GOLDEN=1 rewrites it; review the diff)")
endif()
