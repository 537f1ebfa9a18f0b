#pragma once
#include "ClothSceneController.h"

#include <vector>

namespace telar::scenes {

/// "reset-drop" puts the cloth back where it started, flat and at rest, to fall again
/// (the clock keeps running, so recordings stay continuous).
class DropController final : public ClothSceneController {
public:
    DropController(ParamValues values, const physics::World& w)
        : ClothSceneController(std::move(values)), startX_(w.state().x) {}

    void update(physics::World& w, double /*t*/, double /*dt*/) override {
        if (!resetPending_ || w.state().x.size() != startX_.size())
            return;
        resetPending_ = false;
        w.state().x = startX_;
        for (auto& v : w.state().v)
            v.setZero();
    }
    void action(physics::World& /*w*/, const QString& id, bool on) override {
        if (id == QLatin1String("reset-drop") && on)
            resetPending_ = true;
    }

private:
    std::vector<physics::Vec3> startX_;
    bool resetPending_ = false;
};

} // namespace telar::scenes
