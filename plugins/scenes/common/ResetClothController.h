#pragma once
#include "ClothSceneController.h"

#include <vector>

namespace telar::scenes {

/// One cloth and one action (the drop's "reset-drop", the drape's "reset-specimen") that puts
/// it back where it started, at rest, to fall or drape again (the clock keeps running, so
/// recordings stay continuous).
class ResetClothController final : public ClothSceneController {
public:
    ResetClothController(ParamValues values, ClothId cloth, std::vector<Vec3> start,
                         QString resetAction)
        : ClothSceneController(std::move(values)), cloth_(cloth), start_(std::move(start)),
          resetAction_(std::move(resetAction)) {}

    void update(SceneContext& s, double /*t*/, double /*dt*/) override {
        if (!resetPending_)
            return;
        resetPending_ = false;
        s.resetCloth(cloth_, start_.data(), static_cast<int>(start_.size()));
    }
    void action(SceneContext& /*s*/, const QString& id, bool on) override {
        if (id == resetAction_ && on)
            resetPending_ = true;
    }

private:
    ClothId cloth_;
    std::vector<Vec3> start_;
    QString resetAction_;
    bool resetPending_ = false;
};

} // namespace telar::scenes
