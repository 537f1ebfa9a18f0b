telar_add_plugin(telar_force_constant KIND force CLASS_NAME ConstantForcePlugin
    SOURCES ConstantForcePlugin.h ConstantForcePlugin.cpp constant.json)
