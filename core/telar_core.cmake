# telar_core: document, plugin host, runner, recording, files. QtCore only (no QtGui).
find_package(Qt6 REQUIRED COMPONENTS Core)
file(GLOB TELAR_CORE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/params/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/runner/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/recording/*.cpp)
file(GLOB TELAR_CORE_HEADERS CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/io/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/params/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/runner/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/recording/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/util/*.h)
add_library(telar_core SHARED ${TELAR_CORE_SOURCES} ${TELAR_CORE_HEADERS})
set_target_properties(telar_core PROPERTIES AUTOMOC ON INSTALL_RPATH "$ORIGIN") # telar_physics
target_include_directories(telar_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(telar_core PUBLIC telar_physics Qt6::Core)
target_compile_definitions(telar_core PRIVATE
    TELAR_PLUGIN_BUILD_DIR="${TELAR_PLUGIN_BUILD_DIR}"
    TELAR_PLUGIN_INSTALL_REL="${TELAR_PLUGIN_INSTALL_DIR}"
    TELAR_VERSION="${PROJECT_VERSION}")
target_compile_definitions(telar_core PUBLIC QT_NO_KEYWORDS)
telar_target_defaults(telar_core)
install(TARGETS telar_core LIBRARY DESTINATION ${TELAR_LIB_INSTALL_DIR})
