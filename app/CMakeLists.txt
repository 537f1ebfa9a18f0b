# telar-cli (headless; the bench part links telar_physics only) and telar (desktop).
add_library(telar_bench STATIC cli/BenchScenario.cpp cli/BenchCommand.cpp cli/ArgParser.cpp)
target_include_directories(telar_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(telar_bench PUBLIC telar_physics)
telar_target_defaults(telar_bench)

if(NOT TELAR_PHYSICS_ONLY)
    # sweep and fit (SweepCommand.cpp): specs, run folders, the local and Slurm executors,
    # the fit search; --plot draws with Qt Charts when it is installed.
    add_library(telar_sweep STATIC cli/SweepSpec.cpp cli/SweepRuns.cpp cli/SweepLocal.cpp
                                   cli/SweepSlurm.cpp cli/FitSearch.cpp cli/SweepCommand.cpp
                                   cli/SweepPlotOptions.cpp)
    target_include_directories(telar_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
    target_link_libraries(telar_sweep PUBLIC telar_core telar_bench)
    # The drawing is a helper process (SweepPlot.h): telar-cli loads no GUI library.
    find_package(Qt6 6.4 QUIET COMPONENTS Widgets Charts)
    if(Qt6Charts_FOUND AND Qt6Widgets_FOUND)
        add_executable(telar-sweep-plot cli/SweepPlotMain.cpp cli/SweepPlot.cpp)
        target_link_libraries(telar-sweep-plot PRIVATE telar_sweep Qt6::Widgets Qt6::Charts)
        telar_target_defaults(telar-sweep-plot)
        # A private helper of telar-cli, beside the private libraries (not a command of
        # its own in bin/): bin/../lib/telar/telar-sweep-plot in the build and the install.
        set_target_properties(telar-sweep-plot PROPERTIES
            RUNTIME_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY} INSTALL_RPATH "$ORIGIN")
        install(TARGETS telar-sweep-plot RUNTIME DESTINATION ${TELAR_LIB_INSTALL_DIR})
    else()
        message(STATUS "Qt Charts not found: telar-cli sweep --plot is left out")
    endif()
    telar_target_defaults(telar_sweep)
endif()

if(TELAR_PHYSICS_ONLY)
    add_executable(telar-cli cli/main.cpp cli/CliCommandsNone.cpp)
    target_link_libraries(telar-cli PRIVATE telar_bench)
else()
    # Each command family has its own file: SceneCommands.cpp (plugins, schema, new, run),
    # RecordingCommands.cpp (info, export), FabricCommands.cpp (fabrics, measure).
    add_executable(telar-cli cli/main.cpp cli/CliCommands.cpp cli/SceneCommands.cpp
                             cli/RecordingCommands.cpp cli/FabricCommands.cpp)
    target_link_libraries(telar-cli PRIVATE telar_bench telar_core telar_sweep)
endif()
telar_target_defaults(telar-cli)
target_compile_definitions(telar-cli PRIVATE TELAR_VERSION_STRING="${PROJECT_VERSION}")
install(TARGETS telar-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(NOT TELAR_PHYSICS_ONLY AND TELAR_BUILD_APP AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/desktop/CMakeLists.txt)
    add_subdirectory(desktop)
endif()
