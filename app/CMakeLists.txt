# telar-cli (headless; the bench part links telar_physics only) and telar (desktop).
add_library(telar_bench STATIC cli/BenchScenario.cpp cli/BenchCommand.cpp cli/ArgParser.cpp)
target_include_directories(telar_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(telar_bench PUBLIC telar_physics)
telar_target_defaults(telar_bench)

if(TELAR_PHYSICS_ONLY)
    add_executable(telar-cli cli/main.cpp cli/CliCommandsNone.cpp)
    target_link_libraries(telar-cli PRIVATE telar_bench)
else()
    # Each command family has its own file: SceneCommands.cpp (plugins, schema, new, run),
    # RecordingCommands.cpp (info, export).
    add_executable(telar-cli cli/main.cpp cli/CliCommands.cpp cli/SceneCommands.cpp
                             cli/RecordingCommands.cpp)
    target_link_libraries(telar-cli PRIVATE telar_bench telar_core)
endif()
telar_target_defaults(telar-cli)
target_compile_definitions(telar-cli PRIVATE TELAR_VERSION_STRING="${PROJECT_VERSION}")
install(TARGETS telar-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(NOT TELAR_PHYSICS_ONLY AND TELAR_BUILD_APP AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/desktop/CMakeLists.txt)
    add_subdirectory(desktop)
endif()
