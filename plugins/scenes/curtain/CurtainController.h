#pragma once
#include "plugin/ScenePlugin.h"

namespace telar {

/// Steers the curtain scene's sphere: while a direction action is held, a constant
/// control force pushes the body (Body::controlForce, N); "up" adds a lift against
/// gravity. The force is recomputed from the held keys in every update(), so it survives
/// rebuilt force lists and restored states.
class CurtainController final : public SceneController {
public:
    struct Settings {
        int body = 0;                                ///< index in World::bodies()
        double pushForce = 12.0;                     ///< N, horizontal steering force
        double liftForce = 30.0;                     ///< N, upward force while "up" is held
        physics::Vec3 start = physics::Vec3::Zero(); ///< m, where "reset-sphere" puts it
    };
    explicit CurtainController(const Settings& s) : s_(s) {}

    void update(physics::World& w, double t, double dt) override;
    void action(physics::World& w, const QString& id, bool on) override;
    bool applyLive(physics::World& w, const QString& key, const QVariant& v) override;
    QVariantMap saveState() const override;
    void restoreState(physics::World& w, const QVariantMap& s) override;

    /// The control force the held keys ask for now, N.
    physics::Vec3 controlForce() const;

private:
    Settings s_;
    bool forward_ = false, back_ = false, left_ = false, right_ = false, up_ = false;
    bool resetPending_ = false;
};

} // namespace telar
