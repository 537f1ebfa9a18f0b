# The installed plugin SDK (docs/plugin-sdk.md): telar_sdk with its headers under
# include/telar/ (their paths below core/ kept) and the CMake package lib/cmake/Telar
# (TelarConfig.cmake, TelarConfigVersion.cmake, TelarTargets.cmake, TelarPlugin.cmake),
# so that an out-of-tree plugin does find_package(Telar) and links Telar::sdk.
# Included by core/telar_core.cmake after telar_sdk is defined.
include(CMakePackageConfigHelpers)

set(TELAR_SDK_INCLUDE_INSTALL_DIR ${CMAKE_INSTALL_INCLUDEDIR}/telar)
set(TELAR_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Telar)

set_target_properties(telar_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS telar_sdk EXPORT TelarTargets
        LIBRARY DESTINATION ${TELAR_LIB_INSTALL_DIR})
# telar_sdk's public headers, at the paths they have below core/.
function(telar_install_sdk_headers)
    foreach(h ${ARGN})
        file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/core ${h})
        get_filename_component(dir ${rel} DIRECTORY)
        install(FILES ${h} DESTINATION ${TELAR_SDK_INCLUDE_INSTALL_DIR}/${dir})
    endforeach()
endfunction()
telar_install_sdk_headers(${TELAR_SDK_HEADERS} ${TELAR_SDK_VALUE_HEADERS})
install(EXPORT TelarTargets NAMESPACE Telar:: DESTINATION ${TELAR_CMAKE_INSTALL_DIR})

# The plugin API versions are read from PluginIds.h, their one definition, never retyped.
file(STRINGS ${PROJECT_SOURCE_DIR}/core/sdk/PluginIds.h ids
     REGEX "^inline constexpr int kPlugin(Api|Compat)Version = [0-9]+;")
foreach(line ${ids})
    if(line MATCHES "kPluginApiVersion = ([0-9]+)")
        set(TELAR_PLUGIN_API_VERSION ${CMAKE_MATCH_1})
    elseif(line MATCHES "kPluginCompatVersion = ([0-9]+)")
        set(TELAR_PLUGIN_COMPAT_VERSION ${CMAKE_MATCH_1})
    endif()
endforeach()
if(NOT TELAR_PLUGIN_API_VERSION OR NOT TELAR_PLUGIN_COMPAT_VERSION)
    message(FATAL_ERROR "core/sdk/PluginIds.h: kPluginApiVersion or kPluginCompatVersion not found")
endif()
set(TELAR_QT_MIN_VERSION 6.4)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/TelarConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/TelarConfig.cmake
    INSTALL_DESTINATION ${TELAR_CMAKE_INSTALL_DIR}
    PATH_VARS TELAR_PLUGIN_INSTALL_DIR)
# Before 1.0 the SDK's headers may change with any minor version: find_package(Telar 0.1)
# takes 0.1.x only. (What the host checks when it loads a plugin is its "apiVersion".)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TelarConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TelarConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/TelarConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/TelarPlugin.cmake
        DESTINATION ${TELAR_CMAKE_INSTALL_DIR})

# The walk-through and the two example plugins (built by CI against the installed package,
# scripts/check-sdk.sh; never part of this build).
set(TELAR_DOC_INSTALL_DIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/telar)
install(FILES ${PROJECT_SOURCE_DIR}/docs/plugin-sdk.md DESTINATION ${TELAR_DOC_INSTALL_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${TELAR_DOC_INSTALL_DIR}/examples
        PATTERN "build*" EXCLUDE)
