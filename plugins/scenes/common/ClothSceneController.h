#pragma once
// Base of the cloth scenes' controllers: keeps the scene values and applies the live
// edits every cloth scene shares (spring stiffness and damping, cloth mass).
#include "SpringSchema.h"
#include "physics/StandardForces.h"
#include "plugin/ScenePlugin.h"

namespace telar::scenes {

class ClothSceneController : public SceneController {
public:
    /// massKey: the scene key holding each cloth's mass in kg ("" = mass not live).
    ClothSceneController(ParamValues values, QString massKey)
        : values_(std::move(values)), massKey_(std::move(massKey)) {}

    bool applyLive(physics::World& w, const QString& key, const QVariant& v) override {
        physics::SpringKind kind;
        if (springKindOfKey(key, &kind)) {
            values_[key] = v;
            w.springs().setParams(kind, springParams(values_, kind));
            return true;
        }
        if (!massKey_.isEmpty() && key == massKey_) {
            values_[key] = v;
            for (int c = 0; c < static_cast<int>(w.cloths().size()); ++c)
                setClothMass(w, c, v.toDouble());
            return true;
        }
        return false;
    }

protected:
    ParamValues values_;
    QString massKey_;
};

} // namespace telar::scenes
