# tests/core: schema, files, recording, plugin host (telar_core).
file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Tests.cpp)
add_executable(telar_core_tests ${CORE_TEST_SOURCES} RecordingTestData.cpp)
target_link_libraries(telar_core_tests PRIVATE telar_core GTest::gtest_main)
target_compile_definitions(telar_core_tests PRIVATE
    TELAR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
telar_target_defaults(telar_core_tests)
gtest_discover_tests(telar_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
