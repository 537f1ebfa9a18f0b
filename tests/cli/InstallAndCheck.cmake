# cmake -DBUILD=<build dir> -DPREFIX=<scratch prefix> -DCHECK=<script> [-DARGS=a;b] -P ...
# Installs the build into a scratch prefix, runs `CHECK PREFIX ARGS...` on it (RunpathCheck.sh
# checks the installed binaries, libraries and plugins the way it checks the build tree;
# scripts/check-sdk.sh builds the example plugins against the installed SDK and runs them),
# and removes the prefix again.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CHECK} ${PREFIX} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
file(REMOVE_RECURSE ${PREFIX})
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${err}${out}")
endif()
message(STATUS "${out}")
