# Scene and force plugin behaviour, run headless. Every *Tests.cpp here joins one binary;
# SceneHarness loads the built plugins from the build tree's plugin folder.
file(GLOB PLUGIN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Tests.cpp)
add_executable(telar_plugin_tests ${PLUGIN_TEST_SOURCES} SceneHarness.h SceneHarness.cpp
    # The energy model's mathematics, tested on its own (EnergiesModelTests.cpp).
    ${PROJECT_SOURCE_DIR}/plugins/forces/energies/StudyEnergies.cpp)
target_include_directories(telar_plugin_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/forces/energies)
target_link_libraries(telar_plugin_tests PRIVATE telar_core GTest::gtest_main)
target_compile_definitions(telar_plugin_tests PRIVATE
    TELAR_TEST_PLUGIN_DIR="${TELAR_PLUGIN_BUILD_DIR}")
telar_target_defaults(telar_plugin_tests)

# The tests load the plugins at run time: build them first.
get_property(plugin_dirs DIRECTORY ${PROJECT_SOURCE_DIR}/plugins PROPERTY SUBDIRECTORIES)
foreach(dir ${plugin_dirs})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
        get_target_property(type ${t} TYPE)
        if(type STREQUAL "MODULE_LIBRARY" OR type STREQUAL "SHARED_LIBRARY")
            add_dependencies(telar_plugin_tests ${t})
        endif()
    endforeach()
endforeach()

gtest_discover_tests(telar_plugin_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugins)

# The plugins include and link the SDK only (issue 12).
add_test(NAME plugins.sdkOnly
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/SdkOnlyCheck.sh ${PROJECT_SOURCE_DIR}/plugins
                 ${TELAR_PLUGIN_BUILD_DIR})
set_tests_properties(plugins.sdkOnly PROPERTIES LABELS plugins)
