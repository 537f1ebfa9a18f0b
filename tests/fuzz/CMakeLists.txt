# libFuzzer targets (clang only; configure a separate build dir, see scripts/fuzz.sh):
#   telar_fuzz_recording   RecordingReader on a memory buffer
#   telar_fuzz_scene_file  SceneFile::parse with a registry of the test plugins
#                          (and the real plugins of this build, when there are any)
set(TELAR_FUZZ_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
set(core_test_plugins ${CMAKE_SOURCE_DIR}/tests/core/plugins)
foreach(p Cloth Push Wind)
    string(TOLOWER ${p} lower)
    set(target fuzz_test_${lower})
    if(p STREQUAL "Cloth")
        set(kind scenes)
    else()
        set(kind forces)
    endif()
    qt_add_plugin(${target} SHARED CLASS_NAME Test${p}Plugin)
    target_sources(${target} PRIVATE ${core_test_plugins}/Test${p}Plugin.h
                                     ${core_test_plugins}/Test${p}Plugin.cpp)
    target_include_directories(${target} PRIVATE ${core_test_plugins})
    target_link_libraries(${target} PRIVATE telar_core)
    set_target_properties(${target} PROPERTIES
        LIBRARY_OUTPUT_DIRECTORY ${TELAR_FUZZ_PLUGIN_DIR}/${kind} AUTOMOC ON)
    telar_rpath_to_libs(${target} ${TELAR_FUZZ_PLUGIN_DIR}/${kind})
    list(APPEND fuzz_plugins ${target})
endforeach()

function(telar_add_fuzzer target)
    add_executable(${target} ${ARGN})
    target_link_libraries(${target} PRIVATE telar_core)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE
        TELAR_FUZZ_PLUGIN_DIR="${TELAR_FUZZ_PLUGIN_DIR}"
        TELAR_PLUGIN_BUILD_DIR="${TELAR_PLUGIN_BUILD_DIR}")
    telar_target_defaults(${target})
endfunction()

telar_add_fuzzer(telar_fuzz_recording FuzzRecordingReader.cpp)
telar_add_fuzzer(telar_fuzz_scene_file FuzzSceneFile.cpp)
add_dependencies(telar_fuzz_scene_file ${fuzz_plugins})
