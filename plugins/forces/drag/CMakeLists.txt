telar_add_plugin(telar_force_drag KIND force CLASS_NAME DragForcePlugin
    SOURCES DragForcePlugin.h DragForcePlugin.cpp drag.json)
