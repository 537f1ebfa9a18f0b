#pragma once
#include "ClothSceneController.h"
#include "SpringSchema.h"

namespace telar::scenes {

/// "toggle-wind" of the row of flags (seed §5.1.2: a key subjects the flags to the wind).
/// Switching it on ramps the wind up again from calm over the wind's ramp-up time (the
/// seed's "viento gradual", §5.1). State is re-applied every step so that it survives a
/// rebuilt force list.
class FlagsController final : public ClothSceneController {
public:
    FlagsController(ParamValues values, bool windOn)
        : ClothSceneController(std::move(values)), on_(windOn) {}

    void update(SceneContext& s, double /*t*/, double /*dt*/) override { apply(s); }
    void action(SceneContext& s, const QString& id, bool on) override {
        if (id == QLatin1String("toggle-wind")) {
            if (on && !on_)
                rampStart_ = s.time();
            on_ = on;
            apply(s);
        }
    }
    QVariantMap saveState() const override {
        return {{QStringLiteral("windOn"), on_}, {QStringLiteral("rampStart"), rampStart_}};
    }
    void restoreState(SceneContext& s, const QVariantMap& state) override {
        on_ = state.value(QStringLiteral("windOn"), true).toBool();
        rampStart_ = state.value(QStringLiteral("rampStart"), 0.0).toDouble();
        apply(s);
    }
    bool windOn() const { return on_; }
    std::optional<bool> toggleState(const QString& id) const override {
        if (id == QLatin1String("toggle-wind"))
            return on_;
        return std::nullopt;
    }

private:
    void apply(SceneContext& s) const {
        setWindActive(s, on_);
        s.setForceControl(QStringLiteral("wind"), QStringLiteral("rampStart"), rampStart_);
    }

    bool on_;
    double rampStart_ = 0.0; ///< s, when the wind was last switched on
};

} // namespace telar::scenes
