# penumbra-bench --vir-costs with a broken file: exit status 2 and a message
# naming the file and the key, before any configuration runs.
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/costs.json "{\"schema\": \"penumbra-hybrid-costs/1\", \"costs\": {\"point_view\": -1}}")
execute_process(COMMAND ${BENCH} --quick --techniques vir --vir-costs ${OUT}/costs.json --out ${OUT}
                RESULT_VARIABLE status ERROR_VARIABLE errors OUTPUT_VARIABLE output)
if(NOT status EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got ${status}: ${errors}${output}")
endif()
if(NOT errors MATCHES "costs.json: costs.point_view: expected a number of nanoseconds, 0 or more")
  message(FATAL_ERROR "the message does not name the file and the key: ${errors}")
endif()
