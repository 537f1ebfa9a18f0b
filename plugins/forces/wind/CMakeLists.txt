telar_add_plugin(telar_force_wind KIND force CLASS_NAME WindForcePlugin
    SOURCES WindForcePlugin.h WindForcePlugin.cpp wind.json)
