# cmake -DCMD=tool -DFILE=file -DEXPECT=code -P expect_exit.cmake: runs
# `tool check file` and fails unless it exits with exactly `code`.
execute_process(COMMAND ${CMD} check ${FILE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc STREQUAL "${EXPECT}")
  message(FATAL_ERROR "penumbra-gltf check ${FILE}: exit ${rc}, expected ${EXPECT}")
endif()
