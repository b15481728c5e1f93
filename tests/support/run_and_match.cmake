# A test that passes only when COMMAND exits 0 *and* its output matches
# EXPECT (a CMake regex; `.` also matches newlines). CTest's own pass regex
# ignores the exit status, so a run that printed
# the line and then crashed or failed would pass. COMMAND's arguments are
# joined by "^^" (penumbra_add_output_test in tests/CMakeLists.txt) and may
# not hold a ";" (a CMake list separator). Standard output and error are
# matched as one stream in the order written, and echoed, so the test's
# FAIL_REGULAR_EXPRESSION still applies.
string(REPLACE "^^" ";" command "${COMMAND}")
execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
message("${output}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "exit status ${status} from: ${command}")
endif()
if(NOT output MATCHES "${EXPECT}")
  message(FATAL_ERROR "the output does not match \"${EXPECT}\"")
endif()
