telar_add_plugin(telar_scene_flag KIND scene CLASS_NAME FlagScenePlugin
    SOURCES FlagScenePlugin.h FlagScenePlugin.cpp FlagController.h flag.json
            ../common/FlagRig.h ../common/SpringSchema.h ../common/ClothSceneController.h
    RESOURCES flag.png
    RESOURCE_PREFIX /scenes/flag)
target_include_directories(telar_scene_flag PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
