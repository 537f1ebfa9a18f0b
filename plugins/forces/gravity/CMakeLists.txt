telar_add_plugin(telar_force_gravity KIND force CLASS_NAME GravityForcePlugin
    SOURCES GravityForcePlugin.h GravityForcePlugin.cpp gravity.json)
