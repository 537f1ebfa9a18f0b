telar_add_plugin(telar_force_attractor KIND force CLASS_NAME AttractorForcePlugin
    SOURCES AttractorForcePlugin.h AttractorForcePlugin.cpp attractor.json)
