# telar_rpath_to_libs(<target> <folder>): a target built into <folder> outside the
# installed layout (test and fuzz plugins) finds telar_core through an $ORIGIN-relative
# RUNPATH to the build's library folder.
function(telar_rpath_to_libs target folder)
    file(RELATIVE_PATH rel ${folder} ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/${rel}")
endfunction()

# Shared compile settings for every Telar target.
function(telar_target_defaults target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                           -Wnon-virtual-dtor -Wno-missing-field-initializers)
endfunction()

# telar_add_plugin(<target> KIND scene|force CLASS_NAME <QObject class>
#                  SOURCES ... [RESOURCES ...] [RESOURCE_PREFIX /scenes/<id>])
# One Qt plugin per folder: metadata JSON beside the sources (named in Q_PLUGIN_METADATA),
# built into the build tree's plugin folder (scanned by the registry) and installed
# under lib/telar/plugins/<kind>s.
function(telar_add_plugin target)
    cmake_parse_arguments(P "" "KIND;CLASS_NAME;RESOURCE_PREFIX" "SOURCES;RESOURCES" ${ARGN})
    qt_add_plugin(${target} SHARED CLASS_NAME ${P_CLASS_NAME})
    target_sources(${target} PRIVATE ${P_SOURCES})
    target_link_libraries(${target} PRIVATE telar_sdk) # the SDK only: no physics, no host
    set_target_properties(${target} PROPERTIES
        LIBRARY_OUTPUT_DIRECTORY ${TELAR_PLUGIN_BUILD_DIR}/${P_KIND}s
        AUTOMOC ON
        INSTALL_RPATH "$ORIGIN/../..") # lib/telar/plugins/<kind>s -> lib/telar
    if(P_RESOURCES)
        if(NOT P_RESOURCE_PREFIX)
            set(P_RESOURCE_PREFIX /${P_KIND}s/${target})
        endif()
        qt_add_resources(${target} ${target}_res PREFIX ${P_RESOURCE_PREFIX} FILES ${P_RESOURCES})
    endif()
    telar_target_defaults(${target})
    install(TARGETS ${target} LIBRARY DESTINATION ${TELAR_PLUGIN_INSTALL_DIR}/${P_KIND}s)
endfunction()
