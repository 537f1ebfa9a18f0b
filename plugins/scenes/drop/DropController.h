#pragma once
#include "ClothSceneController.h"

#include <vector>

namespace telar::scenes {

/// "reset-drop" puts the cloth back where it started, flat and at rest, to fall again
/// (the clock keeps running, so recordings stay continuous).
class DropController final : public ClothSceneController {
public:
    DropController(ParamValues values, ClothId cloth, std::vector<Vec3> start)
        : ClothSceneController(std::move(values)), cloth_(cloth), start_(std::move(start)) {}

    void update(SceneContext& s, double /*t*/, double /*dt*/) override {
        if (!resetPending_)
            return;
        resetPending_ = false;
        s.resetCloth(cloth_, start_.data(), static_cast<int>(start_.size()));
    }
    void action(SceneContext& /*s*/, const QString& id, bool on) override {
        if (id == QLatin1String("reset-drop") && on)
            resetPending_ = true;
    }

private:
    ClothId cloth_;
    std::vector<Vec3> start_;
    bool resetPending_ = false;
};

} // namespace telar::scenes
