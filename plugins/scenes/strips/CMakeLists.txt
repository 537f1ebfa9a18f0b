file(GLOB STRIP_ICONS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/icons/*.png)
telar_add_plugin(telar_scene_strips KIND scene CLASS_NAME StripsScenePlugin
    SOURCES StripsScenePlugin.h StripsScenePlugin.cpp StripsController.h StripsController.cpp
            strips.json
    RESOURCES ${STRIP_ICONS}
    RESOURCE_PREFIX /scenes/strips)
