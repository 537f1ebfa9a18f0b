telar_add_plugin(telar_scene_flags KIND scene CLASS_NAME FlagsScenePlugin
    SOURCES FlagsScenePlugin.h FlagsScenePlugin.cpp FlagsController.h flags.json
            ../common/FlagRig.h ../common/SpringSchema.h ../common/ClothSceneController.h
    RESOURCES flag1.png flag2.png flag3.png flag4.png flag5.png
    RESOURCE_PREFIX /scenes/flags)
target_include_directories(telar_scene_flags PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
