# tests/core: schema, files, recording, plugin host (telar_core).
file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Tests.cpp)
add_executable(telar_core_tests ${CORE_TEST_SOURCES} RecordingTestData.cpp)
target_link_libraries(telar_core_tests PRIVATE telar_core GTest::gtest_main)
target_compile_definitions(telar_core_tests PRIVATE
    TELAR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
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
