# cmake -DEXPECTED=<code> -DCOMMAND="<exe>;<args...>" -P ExpectExit.cmake
# Runs the command and fails unless it exits with EXPECTED and prints a one-line message
# (matching MATCH, when given).
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECTED)
    message(FATAL_ERROR "exit code ${rc}, expected ${EXPECTED}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "(^|\n)telar: ")
    message(FATAL_ERROR "expected a 'telar: ...' message on stderr, got: ${err}")
endif()
if(DEFINED MATCH AND NOT err MATCHES "${MATCH}")
    message(FATAL_ERROR "stderr does not match '${MATCH}': ${err}")
endif()
message(STATUS "exit ${rc}: ${err}")
