# telar_add_plugin(<target> KIND scene|force SOURCES <file>... [METADATA <file.json>]
#                  [CLASS_NAME <class>] [OUTPUT_DIRECTORY <dir>])
# A Telar plugin outside Telar's own build (docs/plugin-sdk.md): a Qt plugin (qt_add_plugin)
# linking Telar::sdk only, with moc on and no undefined symbol left for the load. METADATA is the JSON named in the plugin's
# Q_PLUGIN_METADATA(... FILE "..."): it is checked here, when CMake configures, so that a
# wrong "kind" or "apiVersion" stops the build with the reason instead of being refused
# later by the host. The library is built into OUTPUT_DIRECTORY (default:
# <build>/plugins/<kind>s), so that TELAR_PLUGIN_PATH=<build>/plugins finds it.
# Part of Telar's CMake package (TelarConfig.cmake includes it).
if(CMAKE_VERSION VERSION_LESS 3.19)
    message(FATAL_ERROR "telar_add_plugin needs CMake 3.19 or newer (string(JSON))")
endif()

# telar_check_plugin_metadata(<file.json> <kind>): fails the configure step unless the file
# has the identity the host requires (Telar's PluginRegistry checks the same when loading).
function(telar_check_plugin_metadata file kind)
    if(NOT EXISTS ${file})
        message(FATAL_ERROR "telar_add_plugin: metadata ${file} does not exist")
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    file(READ ${file} json)
    string(JSON type ERROR_VARIABLE err TYPE "${json}")
    if(err OR NOT type STREQUAL "OBJECT")
        message(FATAL_ERROR "telar_add_plugin: ${file} is not a JSON object ${err}")
    endif()
    foreach(key id kind)
        string(JSON value ERROR_VARIABLE err GET "${json}" ${key})
        if(err OR value STREQUAL "")
            message(FATAL_ERROR "telar_add_plugin: ${file} has no \"${key}\" string")
        endif()
        set(md_${key} ${value})
    endforeach()
    if(NOT md_kind STREQUAL kind)
        message(FATAL_ERROR
            "telar_add_plugin: ${file}: \"kind\" is \"${md_kind}\" but KIND is ${kind}")
    endif()
    string(JSON api ERROR_VARIABLE err GET "${json}" apiVersion)
    string(JSON apiType ERROR_VARIABLE err2 TYPE "${json}" apiVersion)
    if(err OR NOT apiType STREQUAL "NUMBER" OR NOT api MATCHES "^[0-9]+$"
       OR api LESS TELAR_PLUGIN_COMPAT_VERSION OR api GREATER TELAR_PLUGIN_API_VERSION)
        if(TELAR_PLUGIN_COMPAT_VERSION EQUAL TELAR_PLUGIN_API_VERSION)
            set(range ${TELAR_PLUGIN_API_VERSION})
        else()
            set(range "${TELAR_PLUGIN_COMPAT_VERSION} to ${TELAR_PLUGIN_API_VERSION}")
        endif()
        message(FATAL_ERROR "telar_add_plugin: ${file}: \"apiVersion\" is \"${api}\"; "
                            "Telar ${Telar_VERSION} loads apiVersion ${range}")
    endif()
endfunction()

function(telar_add_plugin target)
    cmake_parse_arguments(P "" "KIND;METADATA;CLASS_NAME;OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
    if(NOT P_KIND MATCHES "^(scene|force)$")
        message(FATAL_ERROR "telar_add_plugin(${target}): KIND must be scene or force")
    endif()
    if(NOT P_SOURCES)
        message(FATAL_ERROR "telar_add_plugin(${target}): no SOURCES")
    endif()
    if(NOT P_CLASS_NAME)
        set(P_CLASS_NAME ${target})
    endif()
    if(NOT P_OUTPUT_DIRECTORY)
        set(P_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins/${P_KIND}s)
    endif()
    qt_add_plugin(${target} SHARED CLASS_NAME ${P_CLASS_NAME})
    target_sources(${target} PRIVATE ${P_SOURCES})
    if(P_METADATA)
        get_filename_component(md ${P_METADATA} ABSOLUTE)
        telar_check_plugin_metadata(${md} ${P_KIND})
        target_sources(${target} PRIVATE ${md})
    endif()
    target_link_libraries(${target} PRIVATE Telar::sdk)
    # Everything a plugin calls is in Telar::sdk, Qt and the C++ library: a symbol none of
    # them defines (an Eigen function declared in Eigen/Core but defined in a header not
    # included, such as cross() without Eigen/Geometry) fails the link here instead of the
    # load in Telar ("undefined symbol").
    if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
        target_link_options(${target} PRIVATE LINKER:--no-undefined)
    endif()
    set_target_properties(${target} PROPERTIES AUTOMOC ON
                          LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIRECTORY})
endfunction()
