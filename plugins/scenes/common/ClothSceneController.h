#pragma once
// Base of the cloth scenes' controllers: keeps the scene values and applies the live
// edits every cloth scene shares (spring stiffness and damping, cloth mass).
#include "SpringSchema.h"
#include "physics/StandardForces.h"
#include "plugin/ScenePlugin.h"

namespace telar::scenes {

class ClothSceneController : public SceneController {
public:
    explicit ClothSceneController(ParamValues values) : values_(std::move(values)) {}

    bool applyLive(physics::World& w, const QString& key, const QVariant& v) override {
        // The spring keys and the cloths' mass ("totalMass") are core's (clothparams).
        if (!clothparams::applyLive(w, key, v))
            return false;
        values_[key] = v;
        return true;
    }

protected:
    ParamValues values_;
};

} // namespace telar::scenes
