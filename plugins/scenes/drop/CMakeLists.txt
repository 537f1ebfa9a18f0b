telar_add_plugin(telar_scene_drop KIND scene CLASS_NAME DropScenePlugin
    SOURCES DropScenePlugin.h DropScenePlugin.cpp ../common/ResetClothController.h drop.json
            ../common/SpringSchema.h ../common/ClothSceneController.h
    RESOURCES cloth.png
    RESOURCE_PREFIX /scenes/drop)
target_include_directories(telar_scene_drop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
