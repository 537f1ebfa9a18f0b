telar_add_plugin(telar_scene_cantilever KIND scene CLASS_NAME CantileverScenePlugin
    SOURCES CantileverScenePlugin.h CantileverScenePlugin.cpp CantileverController.h
            cantilever.json ../common/TextileTest.h ../common/ClothSceneController.h)
target_include_directories(telar_scene_cantilever PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
