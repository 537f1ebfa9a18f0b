#pragma once
#include "sdk/ScenePlugin.h"

namespace telar {

/// Steers the curtain scene's sphere: while a direction action is held, a constant
/// control force pushes the body (SceneContext::setBodyControlForce, N); "up" adds a lift against
/// gravity. The force is recomputed from the held keys in every update(), so it survives
/// rebuilt force lists and restored states.
class CurtainController final : public SceneController {
public:
    struct Settings {
        BodyId body;               ///< the steered sphere
        ColliderId floor;          ///< for "floorFriction"
        double pushForce = 12.0;   ///< N, horizontal steering force
        double liftForce = 30.0;   ///< N, upward force while "up" is held
        Vec3 start = Vec3::Zero(); ///< m, where "reset-sphere" puts it
    };
    explicit CurtainController(const Settings& s) : s_(s) {}

    void update(SceneContext& s, double t, double dt) override;
    void action(SceneContext& s, const QString& id, bool on) override;
    bool applyLive(SceneContext& s, const QString& key, const QVariant& v) override;
    QVariantMap saveState() const override;
    void restoreState(SceneContext& s, const QVariantMap& state) override;

    /// The control force the held keys ask for now, N.
    Vec3 controlForce() const;

private:
    Settings s_;
    bool forward_ = false, back_ = false, left_ = false, right_ = false, up_ = false;
    bool resetPending_ = false;
};

} // namespace telar
