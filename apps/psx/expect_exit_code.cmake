# Runs COMMAND with ARGS and fails unless it exits with EXPECTED.
execute_process(COMMAND ${COMMAND} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECTED)
  message(FATAL_ERROR "expected exit code ${EXPECTED}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
message(STATUS "exit code ${rc} as expected; stderr: ${err}")
