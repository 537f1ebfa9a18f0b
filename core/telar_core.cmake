# telar_sdk: what a plugin links, and all it links (docs/plugin-sdk.md): the SDK's
# interfaces and value types (sdk/) and the parameter schema. No physics, no host.
find_package(Qt6 REQUIRED COMPONENTS Core)
set(TELAR_SDK_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/params/ParamSchema.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sdk/ClothParams.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sdk/SceneAction.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sdk/FabricLibrary.cpp)
file(GLOB TELAR_SDK_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/*.h)
set(TELAR_SDK_VALUE_HEADERS ${CMAKE_CURRENT_SOURCE_DIR}/params/ParamSchema.h
    ${CMAKE_CURRENT_SOURCE_DIR}/params/ParamSpec.h ${CMAKE_CURRENT_SOURCE_DIR}/util/Result.h)
add_library(telar_sdk SHARED ${TELAR_SDK_SOURCES} ${TELAR_SDK_HEADERS} ${TELAR_SDK_VALUE_HEADERS})
set_target_properties(telar_sdk PROPERTIES AUTOMOC OFF INSTALL_RPATH "")
target_include_directories(telar_sdk PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/telar>)
target_link_libraries(telar_sdk PUBLIC Qt6::Core Eigen3::Eigen)
# The fabric presets (FabricLibrary::builtIn), as :/telar/fabrics/fabrics.json.
qt_add_resources(telar_sdk telar_fabrics PREFIX /telar BASE ${PROJECT_SOURCE_DIR}/resources
    FILES ${PROJECT_SOURCE_DIR}/resources/fabrics/fabrics.json)
target_compile_features(telar_sdk PUBLIC cxx_std_20) # the headers need it (= default, ...)
target_compile_definitions(telar_sdk PUBLIC QT_NO_KEYWORDS)
telar_target_defaults(telar_sdk)
# Installed with its headers and a CMake package (find_package(Telar), Telar::sdk).
include(TelarSdkPackage)

# telar_core: document, plugin host, runner, recording, files. QtCore only (no QtGui).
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
list(REMOVE_ITEM TELAR_CORE_SOURCES ${TELAR_SDK_SOURCES})
add_library(telar_core SHARED ${TELAR_CORE_SOURCES} ${TELAR_CORE_HEADERS})
set_target_properties(telar_core PROPERTIES AUTOMOC ON INSTALL_RPATH "$ORIGIN") # telar_physics
target_include_directories(telar_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(telar_core PUBLIC telar_sdk telar_physics Qt6::Core)
target_compile_definitions(telar_core PRIVATE
    TELAR_PLUGIN_BUILD_DIR="${TELAR_PLUGIN_BUILD_DIR}"
    TELAR_PLUGIN_INSTALL_REL="${TELAR_PLUGIN_INSTALL_DIR}"
    TELAR_VERSION="${PROJECT_VERSION}")
target_compile_definitions(telar_core PUBLIC QT_NO_KEYWORDS)
telar_target_defaults(telar_core)
install(TARGETS telar_core LIBRARY DESTINATION ${TELAR_LIB_INSTALL_DIR})
