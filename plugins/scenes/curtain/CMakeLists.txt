telar_add_plugin(telar_scene_curtain KIND scene CLASS_NAME CurtainScenePlugin
    SOURCES CurtainScenePlugin.h CurtainScenePlugin.cpp CurtainController.h CurtainController.cpp
            curtain.json
    RESOURCES textures/linen.png
    RESOURCE_PREFIX /scenes/curtain)
