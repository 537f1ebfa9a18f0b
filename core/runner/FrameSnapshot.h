#pragma once
#include "physics/Types.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace telar {

/// An immutable copy of what is visible at one instant: handed from the simulation
/// thread to the viewport and the recorder.
struct FrameSnapshot {
    double time = 0.0;      ///< s
    std::uint64_t step = 0; ///< dt steps since the start
    struct ClothFrame {
        std::vector<float> positions;      ///< xyz per particle
        std::vector<float> normals;        ///< xyz per particle, unit
        std::vector<std::uint32_t> pinned; ///< local indices of the pinned particles
    };
    std::vector<ClothFrame> cloths;
    struct BodyFrame {
        physics::Vec3 position;
        double radius = 0.0;
    };
    std::vector<BodyFrame> bodies;
    // diagnostics
    double kineticEnergy = 0.0;  ///< J
    double maxStrain = 0.0;      ///< largest structural strain
    double stepsPerSecond = 0.0; ///< physics steps per wall second, recent average
    bool healthy = true;
    QString issue; ///< the health message when !healthy
};

} // namespace telar
