telar_add_plugin(telar_scene_drape KIND scene CLASS_NAME DrapeScenePlugin
    SOURCES DrapeScenePlugin.h DrapeScenePlugin.cpp ../common/ResetClothController.h drape.json
            ../common/TextileTest.h ../common/ClothSceneController.h)
target_include_directories(telar_scene_drape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
