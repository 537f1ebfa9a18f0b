cmake_minimum_required(VERSION 3.25)
project(Telar VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Author and simulate cloth scenes")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(TELAR_PHYSICS_ONLY "Build only the Qt-free physics library, its tests and the bench" OFF)
option(TELAR_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TELAR_BUILD_APP "Build the Qt3D desktop app (needs Qt6 3D)" ON)
option(TELAR_BUILD_FUZZERS "Build libFuzzer targets (clang only)" OFF)
option(TELAR_USE_OPENMP "Use OpenMP for the physics hot loops" ON)
option(TELAR_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(TELAR_SANITIZE)
    # Any report aborts the program (no recovery), so a test that trips one fails.
    set(TELAR_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
                             -fno-sanitize-recover=all)
    add_compile_options(${TELAR_SANITIZE_FLAGS})
    add_link_options(${TELAR_SANITIZE_FLAGS})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TelarHelpers)

include(GNUInstallDirs)
# Private libraries (no stable ABI: telar_core, telar_physics) and the plugins live in
# lib/telar/, not in the linker's search path.
set(TELAR_LIB_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/telar)
set(TELAR_PLUGIN_INSTALL_DIR ${TELAR_LIB_INSTALL_DIR}/plugins)
# The build tree mirrors the installed layout (bin/, lib/telar/, lib/telar/plugins/), so a
# binary carries the same $ORIGIN-relative RUNPATH in both and nothing is rewritten at
# install time. (CMake's in-place rewrite pads the build RUNPATH with empty entries, which
# make the loader search the current directory: a library dropped beside a scene file
# would run before main. tests/RunpathCheck.sh guards this.)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${TELAR_LIB_INSTALL_DIR})
set(TELAR_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/${TELAR_PLUGIN_INSTALL_DIR})
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
file(RELATIVE_PATH TELAR_BIN_TO_LIB /${CMAKE_INSTALL_BINDIR} /${TELAR_LIB_INSTALL_DIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${TELAR_BIN_TO_LIB}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(TELAR_USE_OPENMP)
    find_package(OpenMP COMPONENTS CXX)
endif()

if(TELAR_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    include(GoogleTest)
endif()

if(NOT TELAR_PHYSICS_ONLY)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
    qt_standard_project_setup()
endif()
if(TELAR_BUILD_FUZZERS)
    # Everything (physics, core, plugins) is instrumented for coverage and sanitizers; only
    # the fuzz targets link libFuzzer's main. See tests/fuzz and scripts/fuzz.sh.
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "TELAR_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
                        -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
add_subdirectory(core)
if(NOT TELAR_PHYSICS_ONLY)
    add_subdirectory(plugins)
    add_subdirectory(resources)
    add_subdirectory(translations)
endif()
add_subdirectory(app)
if(TELAR_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(TELAR_BUILD_FUZZERS AND NOT TELAR_PHYSICS_ONLY)
    add_subdirectory(tests/fuzz)
endif()
if(NOT TELAR_PHYSICS_ONLY)
    include(TelarPackaging)
endif()
