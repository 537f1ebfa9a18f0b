#pragma once
// Base of the cloth scenes' controllers: keeps the scene values and applies the live
// edits every cloth scene shares (spring stiffness and damping, cloth mass).
#include "SpringSchema.h"
#include "physics/StandardForces.h"
#include "plugin/ScenePlugin.h"

namespace telar::scenes {

class ClothSceneController : public SceneController {
public:
    /// massKey: "totalMass" when each cloth's mass in kg is live, "" when it is not.
    ClothSceneController(ParamValues values, QString massKey)
        : values_(std::move(values)), massKey_(std::move(massKey)) {}

    bool applyLive(physics::World& w, const QString& key, const QVariant& v) override {
        // The spring keys and the cloths' mass ("totalMass") are core's (clothparams).
        if (key != massKey_ && key == QLatin1String("totalMass"))
            return false;
        if (!clothparams::applyLive(w, key, v))
            return false;
        values_[key] = v;
        return true;
    }

protected:
    ParamValues values_;
    QString massKey_;
};

} // namespace telar::scenes
