# cmake -DBUILD=<build dir> -DPREFIX=<scratch prefix> -DCHECK=<RunpathCheck.sh> -P ...
# Installs the build into a scratch prefix and checks the installed binaries, libraries and
# plugins the way RunpathCheck.sh checks the build tree.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CHECK} ${PREFIX} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
file(REMOVE_RECURSE ${PREFIX})
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${err}${out}")
endif()
message(STATUS "${out}")
