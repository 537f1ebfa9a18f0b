telar_add_plugin(telar_force_energies KIND force CLASS_NAME EnergiesForcePlugin
    SOURCES EnergiesForcePlugin.h EnergiesForcePlugin.cpp StudyEnergies.h StudyEnergies.cpp
            energies.json)
