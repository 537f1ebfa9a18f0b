# Core tests: schema, scene files, plugin host, runner, telar-cli exit codes.
# The test plugins are built into folders of their own (never the main plugin folder), so
# that the app and telar-cli do not see them unless TELAR_PLUGIN_PATH points there.
set(TELAR_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/testplugins)
set(TELAR_TEST_BROKEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/brokenplugins)

# telar_add_test_plugin(<target> DIR <folder> SOURCES ...)
function(telar_add_test_plugin target)
    cmake_parse_arguments(P "" "DIR;CLASS_NAME" "SOURCES" ${ARGN})
    qt_add_plugin(${target} SHARED CLASS_NAME ${P_CLASS_NAME})
    target_sources(${target} PRIVATE ${P_SOURCES})
    target_link_libraries(${target} PRIVATE telar_sdk) # what a real plugin links, no more
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/broken)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${P_DIR} AUTOMOC ON)
    telar_rpath_to_libs(${target} ${P_DIR})
    telar_target_defaults(${target})
    set(TELAR_TEST_PLUGIN_TARGETS ${TELAR_TEST_PLUGIN_TARGETS} ${target} PARENT_SCOPE)
endfunction()

set(TELAR_TEST_PLUGIN_TARGETS)
telar_add_test_plugin(test_cloth DIR ${TELAR_TEST_PLUGIN_DIR}/scenes CLASS_NAME TestClothPlugin
    SOURCES plugins/TestClothPlugin.h plugins/TestClothPlugin.cpp)
telar_add_test_plugin(test_push DIR ${TELAR_TEST_PLUGIN_DIR}/forces CLASS_NAME TestPushPlugin
    SOURCES plugins/TestPushPlugin.h plugins/TestPushPlugin.cpp)
telar_add_test_plugin(test_wind DIR ${TELAR_TEST_PLUGIN_DIR}/forces CLASS_NAME TestWindPlugin
    SOURCES plugins/TestWindPlugin.h plugins/TestWindPlugin.cpp)

# Deliberately broken plugins: each must be refused with a readable reason.
telar_add_test_plugin(broken_wrong_iid DIR ${TELAR_TEST_BROKEN_DIR} CLASS_NAME WrongIidPlugin
    SOURCES broken/WrongIid.cpp)
telar_add_test_plugin(broken_wrong_api DIR ${TELAR_TEST_BROKEN_DIR} CLASS_NAME WrongApiPlugin
    SOURCES broken/WrongApi.cpp)
telar_add_test_plugin(broken_old_api DIR ${TELAR_TEST_BROKEN_DIR} CLASS_NAME OldApiPlugin
    SOURCES broken/OldApi.cpp)
telar_add_test_plugin(broken_kind_mismatch DIR ${TELAR_TEST_BROKEN_DIR}
    CLASS_NAME KindMismatchPlugin SOURCES broken/KindMismatch.cpp)
telar_add_test_plugin(broken_missing_symbol DIR ${TELAR_TEST_BROKEN_DIR}
    CLASS_NAME MissingSymbolPlugin SOURCES broken/MissingSymbol.cpp)
# The undefined function must stay undefined in the .so (the loader, not the linker, fails).
target_link_options(broken_missing_symbol PRIVATE LINKER:--unresolved-symbols=ignore-all)
telar_add_test_plugin(broken_dup_a DIR ${TELAR_TEST_BROKEN_DIR} CLASS_NAME DupForcePlugin
    SOURCES broken/DupForce.cpp)
telar_add_test_plugin(broken_dup_b DIR ${TELAR_TEST_BROKEN_DIR} CLASS_NAME DupForcePlugin
    SOURCES broken/DupForce.cpp)
add_library(broken_not_a_plugin SHARED broken/NotAPlugin.cpp)
set_target_properties(broken_not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TELAR_TEST_BROKEN_DIR}
                      INSTALL_RPATH "")
# A text file named like a library, and a file that is not a library at all (ignored).
file(MAKE_DIRECTORY ${TELAR_TEST_BROKEN_DIR})
file(WRITE ${TELAR_TEST_BROKEN_DIR}/text_named.so "this is not a shared library\n")
file(WRITE ${TELAR_TEST_BROKEN_DIR}/README.txt "not a plugin, not a .so: the registry ignores it\n")

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Tests.cpp)
add_executable(telar_core_tests ${CORE_TEST_SOURCES} TestMain.cpp TestSupport.h CliSupport.h
    RecordingTestData.h RecordingTestData.cpp)
find_package(Qt6 REQUIRED COMPONENTS Gui) # SweepTests reads the --plot PNG
target_link_libraries(telar_core_tests PRIVATE telar_core telar_sweep Qt6::Gui GTest::gtest)
target_compile_definitions(telar_core_tests PRIVATE
    TELAR_TEST_PLUGIN_DIR="${TELAR_TEST_PLUGIN_DIR}"
    TELAR_TEST_BROKEN_DIR="${TELAR_TEST_BROKEN_DIR}"
    TELAR_CLI_PATH="$<TARGET_FILE:telar-cli>"
    TELAR_FUZZ_DIR="${CMAKE_SOURCE_DIR}/tests/fuzz"
    TELAR_PLUGIN_BUILD_DIR="${TELAR_PLUGIN_BUILD_DIR}")
add_dependencies(telar_core_tests ${TELAR_TEST_PLUGIN_TARGETS} broken_not_a_plugin telar-cli)
telar_target_defaults(telar_core_tests)
gtest_discover_tests(telar_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Optional: the OBJ+PC2 export read back by Blender's Mesh Cache modifier. Only when a
# `blender` is installed; ctest never needs it.
add_executable(telar_write_sample_recording WriteSampleRecording.cpp)
target_link_libraries(telar_write_sample_recording PRIVATE telar_core)
target_compile_definitions(telar_write_sample_recording PRIVATE
    TELAR_VERSION_STRING="${PROJECT_VERSION}")
telar_target_defaults(telar_write_sample_recording)
find_program(TELAR_BLENDER blender)
if(TELAR_BLENDER)
    add_test(NAME Blender.Pc2ExportReproducesRecording
        COMMAND ${CMAKE_SOURCE_DIR}/tests/blender/run_check.sh ${TELAR_BLENDER}
                $<TARGET_FILE:telar_write_sample_recording> $<TARGET_FILE:telar-cli>
                ${CMAKE_CURRENT_BINARY_DIR}/blender-check)
    set_tests_properties(Blender.Pc2ExportReproducesRecording PROPERTIES
        LABELS "blender;optional" TIMEOUT 300)
endif()
