# Scene and force plugin tests: headless runs of the real plugin .so files.
file(GLOB PLUGIN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Tests.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/SceneHarness.cpp)
add_executable(telar_plugin_tests ${PLUGIN_TEST_SOURCES})
target_link_libraries(telar_plugin_tests PRIVATE telar_core GTest::gtest_main)
target_compile_definitions(telar_plugin_tests PRIVATE
    TELAR_SCENE_TEST_PLUGIN_DIR="${TELAR_PLUGIN_BUILD_DIR}")
telar_target_defaults(telar_plugin_tests)
# The plugins are loaded at run time: build them with the tests.
foreach(p telar_scene_curtain telar_scene_theatre telar_scene_strips telar_force_gravity
          telar_force_drag telar_force_wind telar_force_constant telar_force_attractor)
    if(TARGET ${p})
        add_dependencies(telar_plugin_tests ${p})
    endif()
endforeach()
gtest_discover_tests(telar_plugin_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugins)
