#pragma once
// Base of the cloth scenes' controllers: keeps the scene values and applies the live
// edits every cloth scene shares (spring stiffness and damping, cloth mass).
#include "sdk/ClothParams.h"
#include "sdk/ScenePlugin.h"

namespace telar::scenes {

class ClothSceneController : public SceneController {
public:
    explicit ClothSceneController(ParamValues values) : values_(std::move(values)) {}

    bool applyLive(SceneContext& s, const QString& key, const QVariant& v) override {
        // The spring keys and the cloths' mass ("totalMass") are the SDK's (clothparams).
        if (!clothparams::applyLive(s, key, v))
            return false;
        values_[key] = v;
        return true;
    }

protected:
    ParamValues values_;
};

} // namespace telar::scenes
