#pragma once
// The banner's controller: the host calls it between steps. It keeps handles (ClothId,
// GridPoint), never pointers, and plain values it can save for a branch from a recording.
#include "sdk/ClothParams.h"
#include "sdk/ScenePlugin.h"

#include <utility>

namespace telar::examples {

class BannerController final : public SceneController {
public:
    BannerController(ClothId cloth, QList<GridPoint> rightRings)
        : cloth_(cloth), rightRings_(std::move(rightRings)) {}

    void update(SceneContext& s, double /*t*/, double /*dt*/) override {
        if (!releasePending_)
            return;
        releasePending_ = false;
        for (const GridPoint& p : rightRings_)
            s.setPinned(cloth_, p, false);
    }
    void action(SceneContext& /*s*/, const QString& id, bool on) override {
        if (id == QLatin1String("release") && on && !released_)
            released_ = releasePending_ = true;
    }
    bool applyLive(SceneContext& s, const QString& key, const QVariant& v) override {
        // Spring stiffness and damping and the mass: the SDK applies its own cloth keys.
        return clothparams::applyLive(s, key, v);
    }
    QVariantMap saveState() const override { return {{QStringLiteral("released"), released_}}; }
    void restoreState(SceneContext& s, const QVariantMap& state) override {
        released_ = state.value(QStringLiteral("released")).toBool();
        releasePending_ = false;
        for (const GridPoint& p : rightRings_)
            s.setPinned(cloth_, p, !released_);
    }

private:
    ClothId cloth_;
    QList<GridPoint> rightRings_; ///< the pins "release" lets go
    bool released_ = false;
    bool releasePending_ = false;
};

} // namespace telar::examples
