telar_add_plugin(telar_scene_theatre KIND scene CLASS_NAME TheatreScenePlugin
    SOURCES TheatreScenePlugin.h TheatreScenePlugin.cpp TheatreController.h TheatreController.cpp
            theatre.json
    RESOURCES textures/velvet.png textures/planks.png
    RESOURCE_PREFIX /scenes/theatre)
