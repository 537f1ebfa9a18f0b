# Command-line manners and what the build leaves on disk: every command answers -h/--help
# and --version on stdout with exit 0, and no binary of the build or the install searches
# the current directory for libraries.
set(help_commands bench plugins schema new run info export sweep fit)
foreach(cmd ${help_commands})
    foreach(flag -h --help)
        add_test(NAME cli.help.${cmd}${flag}
                 COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:telar-cli>;${cmd};${flag}"
                         "-DMATCH=^usage: telar-cli ${cmd} .*exit codes: 0 done"
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectHelp.cmake)
    endforeach()
endforeach()
# Help wins over the other arguments, even invalid ones.
add_test(NAME cli.help.run-after-bad-args
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:telar-cli>;run;--bogus;--help"
                 "-DMATCH=^usage: telar-cli run " -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectHelp.cmake)
add_test(NAME cli.help.help-command
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:telar-cli>;help;export"
                 "-DMATCH=^usage: telar-cli export " -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectHelp.cmake)
foreach(flag -h --help)
    add_test(NAME cli.help.telar-cli${flag}
             COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:telar-cli>;${flag}"
                     "-DMATCH=^usage: telar-cli COMMAND.*  run .*exit codes"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectHelp.cmake)
endforeach()
add_test(NAME cli.version.telar-cli
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:telar-cli>;--version"
                 "-DMATCH=^telar-cli ${PROJECT_VERSION}\n$"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectHelp.cmake)
if(TARGET telar)
    foreach(flag -h --help)
        add_test(NAME cli.help.telar${flag}
                 COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:telar>;${flag}"
                         "-DMATCH=^usage: telar .*exit codes: 0 done"
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectHelp.cmake)
    endforeach()
    add_test(NAME cli.version.telar
             COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:telar>;--version"
                     "-DMATCH=^telar ${PROJECT_VERSION}\n$"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectHelp.cmake)
    # Without a display the window is refused with one line and exit 2 (never Qt's abort).
    add_test(NAME cli.telar.no-display
             COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                     --unset=QT_QPA_PLATFORM ${CMAKE_COMMAND} -DEXPECTED=2
                     "-DCOMMAND=$<TARGET_FILE:telar>;--scene;flag"
                     -P ${CMAKE_SOURCE_DIR}/tests/app/ExpectExit.cmake)
endif()

add_test(NAME build.runpath
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/RunpathCheck.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_BINARY_DIR}/lib ${CMAKE_BINARY_DIR}/tests)
add_test(NAME install.runpath
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-check
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/RunpathCheck.sh
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallAndCheck.cmake)
# The installed SDK (docs/plugin-sdk.md): examples/force-plugin and examples/scene-plugin
# configured and built against `cmake --install` into a scratch prefix (find_package(Telar)),
# loaded into the installed telar-cli through TELAR_PLUGIN_PATH and run (scripts/check-sdk.sh;
# CI runs the same script on the installed Debian package). About a minute: it compiles.
add_test(NAME install.sdk-examples
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-sdk
                 -DCHECK=${PROJECT_SOURCE_DIR}/scripts/check-sdk.sh
                 "-DARGS=${PROJECT_SOURCE_DIR}/examples;${CMAKE_CURRENT_BINARY_DIR}/sdk-examples"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallAndCheck.cmake)
set_tests_properties(install.sdk-examples PROPERTIES LABELS sdk TIMEOUT 600)
