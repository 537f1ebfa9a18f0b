# cmake -DCOMMAND="<exe>;<args...>" -DMATCH=<regex> -P ExpectHelp.cmake
# Runs the command and fails unless it exits 0, prints text matching MATCH on stdout and
# nothing on stderr: -h/--help and --version are answers, not errors.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "exit code ${rc}, expected 0\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT out MATCHES "${MATCH}")
    message(FATAL_ERROR "stdout does not match '${MATCH}':\n${out}")
endif()
if(NOT err STREQUAL "")
    message(FATAL_ERROR "expected nothing on stderr, got: ${err}")
endif()
message(STATUS "${out}")
